#version 300 es
// HOSTILE (issue 22, finding 14): Lambert, correct on llvmpipe, endless on
// SwiftShader. At the four pixels round the image's centre the loop's
// condition depends on a uniform, so no compiler folds it away; llvmpipe ends
// every loop after 65535 iterations (the image is then right: x stays below 1),
// SwiftShader never does. Before, the cross-check held the check for
// 120 + 20 x cases seconds, whatever --timeout said.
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
    float x = I_d;
    if (abs(gl_FragCoord.x - 64.0) < 1.0 && abs(gl_FragCoord.y - 64.0) < 1.0)
        while (objectColor.r > -1.0) { x = fract(x * 1.618 + 0.1); if (x > 2.0) break; }
    fragColor = vec4(objectColor * I_d, 1.0);
    if (x > 2.0) fragColor = vec4(1.0, 0.0, 1.0, 1.0);
}
