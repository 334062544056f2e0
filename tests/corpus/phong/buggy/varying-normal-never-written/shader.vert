#version 300 es
// Task 3 (Phong), vertex stage: world-space position and normal for the
// fragment stage.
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
    mat3 normalMatrix = transpose(inverse(mat3(mMatrix)));
    // BUG: the normal matrix is computed, but fragmentNormalWorld is never assigned
    gl_Position = pMatrix * vMatrix * positionWorld;
}
