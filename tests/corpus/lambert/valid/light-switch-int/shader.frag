#version 300 es
// A correct Lambert shader with an int light-type switch ("Light Type": 0
// point, 1 directional): both branches are judged, on every case.
precision highp float;

in vec3 fragmentPositionWorld;
in vec3 fragmentNormalWorld;

uniform vec3 uLightPos;
uniform vec3 uLightDir;
uniform int uLightType;
uniform vec3 objectColor;

out vec4 fragColor;

void main() {
    vec3 n = normalize(fragmentNormalWorld);
    vec3 l = uLightType == 1 ? normalize(uLightDir) : normalize(uLightPos - fragmentPositionWorld);
    fragColor = vec4(objectColor * clamp(dot(n, l), 0.0, 1.0), 1.0);
}
