#version 300 es
// A light-type switch whose point branch aims at the camera instead of the
// light: the directional branch is right, so only the point cases show it.
// The switch is active, so glint runs every case (issue 19, item 4).
precision highp float;

in vec3 fragmentPositionWorld;
in vec3 fragmentNormalWorld;

uniform vec3 lightDirection;
uniform vec3 cameraPosition;
uniform bool directionalLight;
uniform vec3 objectColor;

out vec4 fragColor;

void main() {
    vec3 n = normalize(fragmentNormalWorld);
    vec3 l = directionalLight ? normalize(lightDirection)
                              : normalize(cameraPosition - fragmentPositionWorld);
    float I_d = clamp(dot(n, l), 0.0, 1.0);
    fragColor = vec4(objectColor * I_d, 1.0);
}
