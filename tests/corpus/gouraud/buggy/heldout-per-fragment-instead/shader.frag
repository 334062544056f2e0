#version 300 es
precision highp float;

in vec3 fragPos;
in vec3 fragNormal;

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
    vec3 N = normalize(fragNormal);
    vec3 L = directionalLight ? normalize(lightDirection) : normalize(lightPosition - fragPos);
    vec3 V = normalize(cameraPosition - fragPos);
    vec3 R = reflect(-L, N);
    float diff = clamp(dot(N, L), 0.0, 1.0);
    float spec = pow(clamp(dot(R, V), 0.0, 1.0), shininess);
    vec3 c = (ka + kd * diff) * objectColor * lightColor + ks * spec * lightColor;
    fragColor = vec4(c, 1.0);
}
