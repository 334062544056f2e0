#version 300 es
precision highp float;

in vec3 vViewPosition;
in vec3 vNormal;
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
out vec4 fragColor;

void main() {
    vec3 n = normalize(vNormal);
    vec3 p = vViewPosition;
    vec3 color;
    vec3 l = uDirectional ? normalize(mat3(viewMatrix) * uLightDirection)
                          : normalize(((viewMatrix * vec4(uLightPosition, 1.0)).xyz) - p);
    vec3 v = normalize(-p);
    float diffuse = uKd * clamp(dot(n, l), 0.0, 1.0);
    vec3 r = reflect(-l, n);
    float specular = uKs * pow(clamp(dot(r, v), 0.0, 1.0), uShininess);
    color = (uKa + diffuse) * uColor * uLightColor + specular * uLightColor;
    fragColor = vec4(color, 1.0);
}
