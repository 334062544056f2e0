#version 300 es
// Task 5 (flat shading), vertex stage: world-space position and normal.
in vec3 vertexPosition;
in vec3 vertexNormal;

uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;

out vec3 vPosition;
out vec3 vNormal;

void main() {
    vec4 world = mMatrix * vec4(vertexPosition, 1.0);
    vPosition = world.xyz;
    vNormal = normalize(transpose(inverse(mat3(mMatrix))) * vertexNormal);
    gl_Position = pMatrix * vMatrix * world;
}
