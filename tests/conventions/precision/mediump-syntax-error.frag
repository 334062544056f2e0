#version 300 es
// A mediump shader with a missing semicolon on line 12 (both compilers report
// it at line 13, where the next statement starts): the messages must point
// at the student's own line although the driver sees the text promoted to highp.
precision mediump float;

in vec3 fragmentPositionWorld;
in vec3 fragmentNormalWorld;
uniform mediump vec3 objectColor;
out vec4 fragColor;

void main() { vec3 n = normalize(fragmentNormalWorld)
    fragColor = vec4(objectColor * n.z, 1.0);
}
