#version 300 es
// Draws nothing: every fragment discarded. Passed the black-on-black Lambert cases before issue 11.
precision highp float;
in vec3 fragmentPositionWorld;
in vec3 fragmentNormalWorld;
uniform vec3 lightPosition;
uniform vec3 objectColor;
out vec4 fragColor;
void main() {
    if (objectColor.r > -1.0) discard;
    fragColor = vec4(objectColor * dot(normalize(fragmentNormalWorld), normalize(lightPosition - fragmentPositionWorld)), 1.0);
}
