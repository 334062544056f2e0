#version 300 es
in vec3 vertexPosition;
in vec3 vertexNormal;

uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;

out vec3 vPosWorld;
out vec3 vNormalWorld;

void main() {
    vec4 wp = mMatrix * vec4(vertexPosition, 1.0);
    vPosWorld = wp.xyz;
    vNormalWorld = transpose(inverse(mat3(mMatrix))) * vertexNormal;
    gl_Position = pMatrix * vMatrix * wp;
}
