#version 300 es
// Blinn-Phong, fragment stage: the specular term uses the half vector
// H = normalize(L + V) instead of the reflection.
precision highp float;

in vec3 fragPos;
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
    vec3 L = directionalLight ? normalize(lightDirection) : normalize(lightPosition - fragPos);
    vec3 V = normalize(-fragPos);  // BUG: the eye at the origin is a view-space fact, this is world space
    vec3 H = normalize(L + V);

    float Ia = ka;
    float Id = kd * clamp(dot(N, L), 0.0, 1.0);
    float Is = ks * pow(clamp(dot(N, H), 0.0, 1.0), shininess);
    vec3 color = (Ia + Id) * objectColor * lightColor + Is * lightColor;
    fragColor = vec4(color, 1.0);
}
