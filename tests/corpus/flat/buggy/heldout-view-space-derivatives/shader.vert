#version 300 es
in vec3 vertexPosition;

uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;

out vec3 posWorld;
out vec3 posView;

void main() {
    vec4 w = mMatrix * vec4(vertexPosition, 1.0);
    vec4 e = vMatrix * w;
    posWorld = w.xyz;
    posView = e.xyz;
    gl_Position = pMatrix * e;
}
