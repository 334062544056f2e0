#version 300 es
// Blinn-Phong with kd and ks swapped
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
    vec3 n = normalize(vNormal);
    vec3 l = directionalLight ? normalize(lightDirection) : normalize(lightPosition - vPos);
    vec3 v = normalize(cameraPosition - vPos);
    vec3 h = normalize(l + v);
    float I_d = ks * clamp(dot(n, l), 0.0, 1.0);                  // BUG: ks
    float I_s = kd * pow(clamp(dot(n, h), 0.0, 1.0), shininess);  // BUG: kd
    fragColor = vec4((ka + I_d) * objectColor * lightColor + I_s * lightColor, 1.0);
}
