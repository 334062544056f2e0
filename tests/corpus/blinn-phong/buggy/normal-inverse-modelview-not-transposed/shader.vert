#version 300 es
in vec3 vertexPosition;
in vec3 vertexNormal;

uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;

out vec3 vPos;
out vec3 vNormal;

void main() {
    mat4 mv = vMatrix * mMatrix;
    vec4 viewPos = mv * vec4(vertexPosition, 1.0);
    vPos = viewPos.xyz;
    vNormal = inverse(mat3(mv)) * vertexNormal;  // BUG: the transpose is missing
    gl_Position = pMatrix * viewPos;
}
