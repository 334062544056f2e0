#version 300 es
precision highp float;

in vec3 vPosWorld;
in vec3 vNormalWorld;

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
    vec3 n = normalize(vNormalWorld);
    vec3 l = directionalLight ? normalize(lightDirection) : normalize(lightPosition - vPosWorld);
    vec3 v = normalize(cameraPosition - vPosWorld);
    vec3 r = reflect(-l, n);
    float Id = kd * clamp(dot(n, l), 0.0, 1.0);
    float Is = pow(ks * clamp(dot(r, v), 0.0, 1.0), shininess);
    fragColor = vec4((ka + Id) * objectColor * lightColor + Is * lightColor, 1.0);
}
