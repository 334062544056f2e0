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
    vec3 N = normalize(fragNormal);
    vec3 L = directionalLight ? normalize(lightDirection) : normalize(lightPosition - fragPosition);
    vec3 V = normalize(cameraPosition - fragPosition);
    vec3 H = normalize(L + V);
    float diff = clamp(dot(N, L), 0.0, 1.0);
    // handout hint: use s' = 4s for Blinn-Phong
    float spec = pow(clamp(dot(N, H), 0.0, 1.0), 4.0 * shininess);
    vec3 color = (ka + kd * diff) * objectColor * lightColor + ks * spec * lightColor;
    fragColor = vec4(color, 1.0);
}
