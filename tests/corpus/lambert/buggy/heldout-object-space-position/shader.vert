#version 300 es
in vec3 vertexPosition;
in vec3 vertexNormal;

uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;

out vec3 position;
out vec3 normal;

void main() {
    position = vertexPosition;
    normal = transpose(inverse(mat3(mMatrix))) * vertexNormal;
    gl_Position = pMatrix * vMatrix * mMatrix * vec4(vertexPosition, 1.0);
}
