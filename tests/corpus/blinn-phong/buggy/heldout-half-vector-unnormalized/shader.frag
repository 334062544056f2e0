#version 300 es
precision highp float;

in vec3 fragPosition;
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
    vec3 n = normalize(fragNormal);
    vec3 l = directionalLight ? normalize(lightDirection) : normalize(lightPosition - fragPosition);
    vec3 v = normalize(cameraPosition - fragPosition);
    vec3 h = l + v;                         // halfway between l and v
    float Id = kd * max(dot(n, l), 0.0);
    float Is = ks * pow(clamp(dot(n, h), 0.0, 1.0), shininess);
    fragColor = vec4((ka + Id) * objectColor * lightColor + Is * lightColor, 1.0);
}
