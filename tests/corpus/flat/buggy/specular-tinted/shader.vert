#version 300 es
// Flat shading, vertex stage: only the world-space position; the fragment
// stage takes the face normal from the position's screen-space derivatives.
in vec3 vertexPosition;

uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;

out vec3 pos;
void main() {
    vec4 world = mMatrix * vec4(vertexPosition, 1.0);
    pos = world.xyz;
    gl_Position = pMatrix * vMatrix * world;
}
