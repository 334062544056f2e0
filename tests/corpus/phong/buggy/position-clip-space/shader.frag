#version 300 es
// Phong lit from gl_Position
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
    vec3 r = normalize(2.0 * dot(n, l) * n - l);
    float I_d = kd * clamp(dot(n, l), 0.0, 1.0);
    float I_s = ks * pow(clamp(dot(r, v), 0.0, 1.0), shininess);
    fragColor = vec4((ka + I_d) * objectColor * lightColor + I_s * lightColor, 1.0);
}
