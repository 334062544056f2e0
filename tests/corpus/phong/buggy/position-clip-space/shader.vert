#version 300 es
in vec3 vertexPosition;
in vec3 vertexNormal;

uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;

out vec3 vPos;
out vec3 vNormal;

void main() {
    gl_Position = pMatrix * vMatrix * mMatrix * vec4(vertexPosition, 1.0);
    vPos = gl_Position.xyz;  // BUG: the projected position, not the world one
    vNormal = mat3(transpose(inverse(mMatrix))) * vertexNormal;
}
