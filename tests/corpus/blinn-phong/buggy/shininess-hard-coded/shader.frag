#version 300 es
// Blinn-Phong with a fixed exponent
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
    float I_d = kd * max(dot(n, l), 0.0);
    float I_s = ks * pow(max(dot(n, h), 0.0), 32.0);  // BUG: hard-coded exponent
    fragColor = vec4((ka + I_d) * objectColor * lightColor + I_s * lightColor, 1.0);
}
