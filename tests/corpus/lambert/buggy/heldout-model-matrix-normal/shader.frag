#version 300 es
precision highp float;

in vec3 fragPos;
in vec3 fragNormal;

uniform vec3 lightPosition;
uniform vec3 lightDirection;
uniform bool directionalLight;
uniform vec3 objectColor;

out vec4 fragColor;

void main() {
    vec3 N = normalize(fragNormal);
    vec3 L = directionalLight ? normalize(lightDirection) : normalize(lightPosition - fragPos);
    float Id = max(dot(N, L), 0.0);
    fragColor = vec4(objectColor * Id, 1.0);
}
