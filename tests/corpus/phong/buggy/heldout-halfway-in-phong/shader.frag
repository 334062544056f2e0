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
    vec3 h = normalize(l + v);
    float diff = clamp(dot(n, l), 0.0, 1.0);
    float spec = pow(clamp(dot(n, h), 0.0, 1.0), shininess);
    vec3 c = (ka + kd * diff) * objectColor * lightColor + ks * spec * lightColor;
    fragColor = vec4(c, 1.0);
}
