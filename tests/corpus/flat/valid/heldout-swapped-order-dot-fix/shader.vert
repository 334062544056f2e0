#version 300 es
in vec3 vertexPosition;
uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;
out vec3 fragmentPositionWorld;
void main() {
    fragmentPositionWorld = (mMatrix * vec4(vertexPosition, 1.0)).xyz;
    gl_Position = pMatrix * vMatrix * vec4(fragmentPositionWorld, 1.0);
}
