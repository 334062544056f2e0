#version 300 es
in vec3 vertexPosition;
in vec3 vertexNormal;
uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;
uniform mat3 normalMatrix;
out vec3 vPos;
out vec3 vNormal;
void main() {
    vPos = (mMatrix * vec4(vertexPosition, 1.0)).xyz;
    vNormal = normalMatrix * vertexNormal;
    gl_Position = pMatrix * vMatrix * vec4(vPos, 1.0);
}
