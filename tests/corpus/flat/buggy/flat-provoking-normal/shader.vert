#version 300 es
// Flat shading, vertex stage: only the world-space position; the fragment
// stage takes the face normal from the position's screen-space derivatives.
in vec3 vertexPosition;
in vec3 vertexNormal;

uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;

out vec3 pos;
flat out vec3 normal;  // flat: no interpolation

void main() {
    vec4 world = mMatrix * vec4(vertexPosition, 1.0);
    pos = world.xyz;
    normal = transpose(inverse(mat3(mMatrix))) * vertexNormal;
    gl_Position = pMatrix * vMatrix * world;
}
