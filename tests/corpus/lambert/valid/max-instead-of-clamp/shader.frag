#version 300 es
// Valid alternative: max(dot, 0) instead of clamp (a dot of unit vectors never exceeds 1),
// directional light only.
precision highp float;
in vec3 fragmentPositionWorld;
in vec3 fragmentNormalWorld;
uniform vec3 lightDirection;
uniform vec3 objectColor;
out vec4 fragColor;
void main() {
    float I_d = max(dot(normalize(fragmentNormalWorld), normalize(lightDirection)), 0.0);
    fragColor = vec4(I_d * objectColor, 1.0);
}
