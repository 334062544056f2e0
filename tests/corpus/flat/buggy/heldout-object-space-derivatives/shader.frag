#version 300 es
precision mediump float;

in vec3 localPos;
in vec3 worldPos;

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
    vec3 N = normalize(cross(dFdx(localPos), dFdy(localPos)));
    vec3 L = directionalLight ? normalize(lightDirection) : normalize(lightPosition - worldPos);
    vec3 V = normalize(cameraPosition - worldPos);
    vec3 H = normalize(L + V);
    float NdotL = clamp(dot(N, L), 0.0, 1.0);
    float NdotH = clamp(dot(N, H), 0.0, 1.0);
    fragColor = vec4((ka + kd * NdotL) * objectColor * lightColor + ks * pow(NdotH, shininess) * lightColor, 1.0);
}
