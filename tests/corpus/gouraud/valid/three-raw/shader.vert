#version 300 es
// three.js RawShaderMaterial, lit in view space with three's normalMatrix.
in vec3 position;
in vec3 normal;
uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
uniform mat3 normalMatrix;
uniform mat4 viewMatrix;
uniform vec3 uLightPosition;
uniform vec3 uLightDirection;
uniform bool uDirectional;
uniform vec3 uColor;
uniform vec3 uLightColor;
uniform float uKa;
uniform float uKd;
uniform float uKs;
uniform float uShininess;

out vec3 vColor;

void main() {
    vec4 viewPos = modelViewMatrix * vec4(position, 1.0);
    vec3 p = viewPos.xyz;
    vec3 n = normalize(normalMatrix * normal);
    vec3 l = uDirectional ? normalize(mat3(viewMatrix) * uLightDirection)
                          : normalize(((viewMatrix * vec4(uLightPosition, 1.0)).xyz) - p);
    vec3 v = normalize(-p);
    float diffuse = uKd * clamp(dot(n, l), 0.0, 1.0);
    vec3 r = reflect(-l, n);
    float specular = uKs * pow(clamp(dot(r, v), 0.0, 1.0), uShininess);
    vColor = (uKa + diffuse) * uColor * uLightColor + specular * uLightColor;
    gl_Position = projectionMatrix * viewPos;
}
