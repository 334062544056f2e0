#version 300 es
precision mediump float;

in vec3 worldPos;
in vec3 worldNormal;

uniform vec3 lightPosition;
uniform vec3 lightDirection;
uniform bool directionalLight;
uniform vec3 objectColor;

out vec4 fragColor;

void main() {
    vec3 L;
    if (directionalLight) {
        L = normalize(lightDirection);
    } else {
        L = normalize(lightPosition - worldPos);
    }
    float diff = max(dot(worldNormal, L), 0.0);
    fragColor = vec4(diff * objectColor, 1.0);
}
