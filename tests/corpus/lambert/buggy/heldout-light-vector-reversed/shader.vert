#version 300 es
in vec3 vertexPosition;
in vec3 vertexNormal;

uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;

out vec3 posW;
out vec3 nrmW;

void main() {
    vec4 p = mMatrix * vec4(vertexPosition, 1.0);
    posW = p.xyz;
    nrmW = transpose(inverse(mat3(mMatrix))) * vertexNormal;
    gl_Position = pMatrix * vMatrix * p;
}
