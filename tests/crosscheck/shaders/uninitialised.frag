#version 300 es
// Lambert with an uninitialised variable: d is written only where n.l > 0.5.
// GLSL leaves its value elsewhere undefined. llvmpipe (LLVM folds the undefined
// value into the assigned one) shows plain Lambert; Chromium's WebGL
// (ANGLE zero-initialises locals) shows black where n.l <= 0.5. The browser
// cross-check must flag it "implementation-dependent" when glint runs it as
// written (--zero-init as-written; by default glint zeroes d as ANGLE does).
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
    vec3 l = directionalLight ? normalize(lightDirection) : normalize(lightPosition - fragmentPositionWorld);
    float d;
    float x = dot(n, l);
    if (x > 0.5) d = x;
    fragColor = vec4(objectColor * d, 1.0);
}
