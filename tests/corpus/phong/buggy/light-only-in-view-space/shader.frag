#version 300 es
// Phong with the light alone in view space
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
    vec3 N = normalize(vNormal);
    // BUG: the light moved to view space, everything else is in world space
    vec3 lightPosView = (vMatrix * vec4(lightPosition, 1.0)).xyz;
    vec3 lightDirView = mat3(vMatrix) * lightDirection;
    vec3 L = directionalLight ? normalize(lightDirView) : normalize(lightPosView - vPos);
    vec3 V = normalize(cameraPosition - vPos);
    vec3 R = reflect(-L, N);
    vec3 colour = (ka + kd * max(dot(N, L), 0.0)) * objectColor * lightColor
                + ks * pow(max(dot(R, V), 0.0), shininess) * lightColor;
    fragColor = vec4(colour, 1.0);
}
