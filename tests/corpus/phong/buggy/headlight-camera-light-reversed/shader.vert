#version 300 es
// Lit from the camera position itself (checked with --param light.position=camera).
in vec3 vertexPosition;
in vec3 vertexNormal;
uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;

out vec3 worldPosition;
out vec3 worldNormal;

void main() {
    vec4 worldPos = mMatrix * vec4(vertexPosition, 1.0);
    worldPosition = worldPos.xyz;
    worldNormal = transpose(inverse(mat3(mMatrix))) * vertexNormal;
    gl_Position = pMatrix * vMatrix * worldPos;
}
