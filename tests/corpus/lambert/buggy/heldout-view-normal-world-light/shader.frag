#version 300 es
precision highp float;

in vec3 fPosition;
in vec3 fNormal;

uniform vec3 lightPosition;
uniform vec3 lightDirection;
uniform bool directionalLight;
uniform vec3 objectColor;

out vec4 fragColor;

void main() {
    vec3 normal = normalize(fNormal);
    vec3 toLight = directionalLight ? normalize(lightDirection) : normalize(lightPosition - fPosition);
    float d = max(0.0, dot(normal, toLight));
    fragColor = vec4(d * objectColor, 1.0);
}
