#version 300 es
// Task 1 (Lambert), fragment stage: colour = objectColor * I_d, I_d = <n, l>
// clamped to [0, 1]. Takes a point light (lightPosition) or a directional one
// (lightDirection, the vector towards the light); directionalLight says which.
precision highp float;

in vec3 fragmentPositionWorld;
in vec3 fragmentNormalWorld;

uniform vec3 lightPosition;
uniform vec3 lightDirection;
uniform bool directionalLight;
uniform vec3 objectColor;

out vec4 fragColor;

void main() {
    vec3 n = normalize(fragmentNormalWorld);
    vec3 l = directionalLight ? normalize(lightDirection)
                              : normalize(lightPosition - fragmentPositionWorld);
    float I_d = clamp(dot(n, l), 0.0, 1.0);
    fragColor = vec4(objectColor * I_d, 1.0);
}
