#version 300 es
// Valid alternative: the vertex stage passes the object-space position; the
// fragment stage rebuilds the world position with mMatrix.
in vec3 vertexPosition;
uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;
out vec3 objectPosition;
void main() {
    objectPosition = vertexPosition;
    gl_Position = pMatrix * vMatrix * mMatrix * vec4(vertexPosition, 1.0);
}
