#version 300 es
// Phong with one light vector for both kinds of light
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
    vec3 lightPos = directionalLight ? lightDirection : lightPosition;
    vec3 L = normalize(lightPos - vPos);  // BUG: a directional light treated as a point at its direction
    vec3 V = normalize(cameraPosition - vPos);
    vec3 R = reflect(-L, N);
    vec3 colour = (ka + kd * max(dot(N, L), 0.0)) * objectColor * lightColor
                + ks * pow(max(dot(R, V), 0.0), shininess) * lightColor;
    fragColor = vec4(colour, 1.0);
}
