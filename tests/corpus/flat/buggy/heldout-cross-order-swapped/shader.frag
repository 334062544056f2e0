#version 300 es
precision highp float;

in vec3 fragmentPositionWorld;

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
    vec3 pos = fragmentPositionWorld;
    vec3 dx = dFdx(pos);
    vec3 dy = dFdy(pos);
    vec3 N = normalize(cross(dy, dx));
    vec3 L = directionalLight ? normalize(lightDirection) : normalize(lightPosition - pos);
    vec3 V = normalize(cameraPosition - pos);
    vec3 H = normalize(L + V);
    float Id = kd * clamp(dot(N, L), 0.0, 1.0);
    float Is = ks * pow(clamp(dot(N, H), 0.0, 1.0), shininess);
    fragColor = vec4((ka + Id) * objectColor * lightColor + Is * lightColor, 1.0);
}
