#version 300 es
// Phong with the two coefficients mixed up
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
    vec3 ambient = ka * lightColor * objectColor;
    vec3 diffuse = ks * max(dot(N, L), 0.0) * lightColor * objectColor;  // BUG: ks where kd belongs
    vec3 specular = kd * pow(max(dot(R, V), 0.0), shininess) * lightColor; // BUG: kd where ks belongs
    fragColor = vec4(ambient + diffuse + specular, 1.0);
}
