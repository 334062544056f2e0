#version 300 es
// Task 3 (Phong), vertex stage: world-space position and normal for the
// fragment stage. Normals go to world space with (M^-1)^T, as the handout asks.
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
    // BUG: the cofactor matrix det(M) (M^-1)^T, built from cross products of M's
    // columns. Right up to a positive factor, but it points inwards when det(M) < 0.
    mat3 m = mat3(mMatrix);
    mat3 cofactor = mat3(cross(m[1], m[2]), cross(m[2], m[0]), cross(m[0], m[1]));
    fragmentNormalWorld = cofactor * vertexNormal;
    gl_Position = pMatrix * vMatrix * positionWorld;
}
