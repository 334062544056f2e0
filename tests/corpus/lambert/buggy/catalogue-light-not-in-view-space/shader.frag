#version 300 es
precision highp float;

in vec3 fragmentPositionView;
in vec3 fragmentNormalView;

uniform vec3 lightPosition;
uniform vec3 lightDirection;
uniform bool directionalLight;
uniform vec3 objectColor;

out vec4 fragColor;

void main() {
    // eye-space lighting
    vec3 n = normalize(fragmentNormalView);
    vec3 l = directionalLight ? normalize(lightDirection)
                              : normalize(lightPosition - fragmentPositionView);
    float I_d = clamp(dot(n, l), 0.0, 1.0);
    fragColor = vec4(objectColor * I_d, 1.0);
}
