#version 300 es
// Lambert vertex stage with gl_Position.w = 0: the object is never drawn.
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
    fragmentNormalWorld = transpose(inverse(mat3(mMatrix))) * vertexNormal;
    gl_Position = vec4((pMatrix * vMatrix * positionWorld).xyz, 0.0);  // w = 0: nothing is drawn
}
