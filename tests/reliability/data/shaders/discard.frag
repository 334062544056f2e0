#version 300 es
// The Lambert reference solution that draws nothing: every fragment is discarded.
// It passed the black-on-black case stiff/light-exactly-behind before issue 11.
precision highp float;

in vec3 fragmentPositionWorld;
in vec3 fragmentNormalWorld;

uniform vec3 lightPosition;
uniform vec3 lightDirection;
uniform bool directionalLight;
uniform vec3 objectColor;

out vec4 fragColor;

void main() {
    if (objectColor.r > -1.0) discard;  // always: the compiler cannot know it
    vec3 n = normalize(fragmentNormalWorld);
    vec3 l = directionalLight ? normalize(lightDirection)
                              : normalize(lightPosition - fragmentPositionWorld);
    float I_d = clamp(dot(n, l), 0.0, 1.0);
    fragColor = vec4(objectColor * I_d, 1.0);
}
