#version 300 es
// One vec4 light: a position (w = 1) or a direction towards the light (w = 0),
// with an int that says which ("Light Type": 0 point, 1 directional).
precision highp float;
in vec3 fragmentPositionWorld;
in vec3 fragmentNormalWorld;
uniform vec4 uLight;
uniform int uLightType;
uniform vec3 objectColor;
out vec4 fragColor;
void main() {
    vec3 n = normalize(fragmentNormalWorld);
    vec3 l = uLightType == 1 ? normalize(uLight.xyz) : normalize(uLight.xyz - fragmentPositionWorld);
    fragColor = vec4(objectColor * clamp(dot(n, l), 0.0, 1.0), 1.0);
}
