#version 300 es
// The normal matrix as a mat4 uniform (inverse-transpose of the model matrix).
in vec3 vertexPosition;
in vec3 vertexNormal;
uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;
uniform mat4 normalMatrix;

out vec3 worldPosition;
out vec3 worldNormal;

void main() {
    vec4 worldPos = mMatrix * vec4(vertexPosition, 1.0);
    worldPosition = worldPos.xyz;
    worldNormal = mat3(normalMatrix) * vertexNormal;
    gl_Position = pMatrix * vMatrix * worldPos;
}
