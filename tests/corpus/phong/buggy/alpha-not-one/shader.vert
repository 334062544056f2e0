#version 300 es
in vec3 vertexPosition;
in vec3 vertexNormal;

uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;

out vec3 vPos;
out vec3 vNormal;

void main() {
    vec4 worldPos = mMatrix * vec4(vertexPosition, 1.0);
    vPos = worldPos.xyz;
    vNormal = mat3(transpose(inverse(mMatrix))) * vertexNormal;
    gl_Position = pMatrix * vMatrix * worldPos;
}
