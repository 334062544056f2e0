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
    vec3 h = normalize(l + v);
    vec3 base = ka * objectColor * lightColor;
    float I_d = ka + kd * clamp(dot(n, l), 0.0, 1.0);
    float I_s = ks * pow(clamp(dot(n, h), 0.0, 1.0), shininess);
    vec3 color = base + I_d * objectColor * lightColor + I_s * lightColor;
    fragColor = vec4(color, 1.0);
}
