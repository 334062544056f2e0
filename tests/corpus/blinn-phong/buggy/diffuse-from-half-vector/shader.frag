#version 300 es
// Blinn-Phong with the half vector in both terms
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

out vec4 fragColor;

void main() {
    vec3 N = normalize(vNormal);
    vec3 L = directionalLight ? normalize(lightDirection) : normalize(lightPosition - vPos);
    vec3 V = normalize(cameraPosition - vPos);
    vec3 H = normalize(L + V);
    float NdotH = max(dot(N, H), 0.0);
    vec3 diffuse = kd * NdotH * objectColor * lightColor;  // BUG: <n,h> in the diffuse term
    vec3 specular = ks * pow(NdotH, shininess) * lightColor;
    fragColor = vec4(ka * objectColor * lightColor + diffuse + specular, 1.0);
}
