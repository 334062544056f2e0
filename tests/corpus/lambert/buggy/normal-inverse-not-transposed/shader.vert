#version 300 es
// Task 1 (Lambert), vertex stage: world-space position and normal for the
// fragment stage. Normals go to world space with the normal matrix.
in vec3 vertexPosition;
in vec3 vertexNormal;

uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;

out vec3 fragmentPositionWorld;
out vec3 fragmentNormalWorld;

void main() {
    vec4 positionWorld = mMatrix * vec4(vertexPosition, 1.0);
    fragmentPositionWorld = positionWorld.xyz;
    fragmentNormalWorld = inverse(mat3(mMatrix)) * vertexNormal;  // BUG: inverse without the transpose
    gl_Position = pMatrix * vMatrix * positionWorld;
}
