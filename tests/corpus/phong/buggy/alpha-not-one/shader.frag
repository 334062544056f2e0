#version 300 es
// Phong drawn with alpha 0.8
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
    vec3 r = reflect(-l, n);
    vec3 c = (ka + kd * max(dot(n, l), 0.0)) * objectColor * lightColor
           + ks * pow(max(dot(r, v), 0.0), shininess) * lightColor;
    fragColor = vec4(c, 0.8);  // BUG: alpha below 1
}
