#version 300 es
// Valid alternative: the face normal from the derivatives of the VIEW-space
// position; l and v in view space too (the camera sits at the origin).
in vec3 vertexPosition;
uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;
out vec3 positionView;
void main() {
    vec4 p = vMatrix * mMatrix * vec4(vertexPosition, 1.0);
    positionView = p.xyz;
    gl_Position = pMatrix * p;
}
