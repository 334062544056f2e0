#version 300 es
// Blinn-Phong in view space, normal by inverse(MV)
precision highp float;

in vec3 vPos;
in vec3 vNormal;

uniform vec3 cameraPosition;
uniform vec3 lightPosition;
uniform vec3 lightDirection;
uniform bool directionalLight;
uniform vec3 lightColor;
uniform vec3 objectColor;
uniform float ka;
uniform float kd;
uniform float ks;
uniform float shininess;
uniform mat4 vMatrix;

out vec4 fragColor;

void main() {
    // Lighting in view space: the camera at the origin.
    vec3 n = normalize(vNormal);
    vec3 lightView = (vMatrix * vec4(lightPosition, 1.0)).xyz;
    vec3 l = directionalLight ? normalize(mat3(vMatrix) * lightDirection) : normalize(lightView - vPos);
    vec3 v = normalize(-vPos);
    vec3 h = normalize(l + v);
    float I_d = kd * max(dot(n, l), 0.0);
    float I_s = ks * pow(max(dot(n, h), 0.0), shininess);
    fragColor = vec4((ka + I_d) * objectColor * lightColor + I_s * lightColor, 1.0);
}
