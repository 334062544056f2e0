#version 300 es
// Takes only a directional light: lightPosition is declared but never read,
// so the point cases are n/a, with a warning naming lightPosition.
precision highp float;

in vec3 fragmentPositionWorld;
in vec3 fragmentNormalWorld;

uniform vec3 lightPosition;
uniform vec3 lightDirection;
uniform vec3 objectColor;

out vec4 fragColor;

void main() {
    vec3 n = normalize(fragmentNormalWorld);
    vec3 l = normalize(lightDirection);
    fragColor = vec4(objectColor * clamp(dot(n, l), 0.0, 1.0), 1.0);
}
