#version 300 es
// A correct Lambert shader whose switch is a bool named isDirectional, bound
// by its name to "Directional Light?".
precision highp float;

in vec3 fragmentPositionWorld;
in vec3 fragmentNormalWorld;

uniform vec3 lightPosition;
uniform vec3 lightDirection;
uniform bool isDirectional;
uniform vec3 objectColor;

out vec4 fragColor;

void main() {
    vec3 n = normalize(fragmentNormalWorld);
    vec3 l = normalize(isDirectional ? lightDirection : lightPosition - fragmentPositionWorld);
    fragColor = vec4(objectColor * clamp(dot(n, l), 0.0, 1.0), 1.0);
}
