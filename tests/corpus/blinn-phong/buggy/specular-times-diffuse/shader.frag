#version 300 es
// Blinn-Phong with the highlight times <n,l>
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
    vec3 h = normalize(l + v);
    float diffuse = clamp(dot(n, l), 0.0, 1.0);
    float specular = pow(clamp(dot(n, h), 0.0, 1.0), shininess);
    vec3 c = (ka + kd * diffuse) * objectColor * lightColor + ks * specular * diffuse * lightColor;  // BUG: * diffuse
    fragColor = vec4(c, 1.0);
}
