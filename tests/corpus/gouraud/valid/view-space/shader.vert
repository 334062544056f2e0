#version 300 es
// Valid alternative: the Phong model per vertex, evaluated in view space (the
// camera sits at the origin). The view transform is rigid, so every dot product
// is the same as in world space. Point and directional light.
in vec3 vertexPosition;
in vec3 vertexNormal;

uniform mat4 mMatrix, vMatrix, pMatrix;
uniform vec3 lightPosition;
uniform vec3 lightDirection;
uniform bool directionalLight;
uniform vec3 lightColor;
uniform vec3 objectColor;
uniform float ka;
uniform float kd;
uniform float ks;
uniform float shininess;

out vec3 shadedColor;

void main() {
    mat4 modelView = vMatrix * mMatrix;
    vec4 positionView = modelView * vec4(vertexPosition, 1.0);
    vec3 n = normalize(mat3(transpose(inverse(modelView))) * vertexNormal);
    vec3 l = directionalLight ? normalize(mat3(vMatrix) * lightDirection)
                              : normalize((vMatrix * vec4(lightPosition, 1.0)).xyz - positionView.xyz);
    vec3 v = normalize(-positionView.xyz);
    vec3 r = normalize(2.0 * dot(n, l) * n - l);
    vec3 surface = objectColor * lightColor;
    shadedColor = ka * surface
                + kd * clamp(dot(n, l), 0.0, 1.0) * surface
                + ks * pow(clamp(dot(r, v), 0.0, 1.0), shininess) * lightColor;
    gl_Position = pMatrix * positionView;
}
