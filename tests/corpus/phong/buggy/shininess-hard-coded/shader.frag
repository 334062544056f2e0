#version 300 es
// Phong with the exponent written as a number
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
    vec3 R = reflect(-L, N);
    float diff = max(dot(N, L), 0.0);
    float spec = pow(max(dot(R, V), 0.0), 16.0);  // BUG: a fixed exponent, not the shininess uniform
    vec3 colour = (ka + kd * diff) * objectColor * lightColor + ks * spec * lightColor;
    fragColor = vec4(colour, 1.0);
}
