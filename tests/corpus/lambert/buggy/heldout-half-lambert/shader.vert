#version 300 es
in vec3 vertexPosition;
in vec3 vertexNormal;

uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;

out vec3 wPos;
out vec3 wNorm;

void main() {
    vec4 p = mMatrix * vec4(vertexPosition, 1.0);
    wPos = p.xyz;
    wNorm = transpose(inverse(mat3(mMatrix))) * vertexNormal;
    gl_Position = pMatrix * vMatrix * p;
}
