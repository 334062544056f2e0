#version 300 es
in vec3 vertexPosition;
in vec3 vertexNormal;
uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;
out vec3 worldPos;
out vec3 worldNormal;
void main() {
    worldPos = vec3(mMatrix * vec4(vertexPosition, 1.0));
    worldNormal = normalize(transpose(inverse(mat3(mMatrix))) * vertexNormal);   // normalised here and again per fragment
    gl_Position = pMatrix * vMatrix * vec4(worldPos, 1.0);
}
