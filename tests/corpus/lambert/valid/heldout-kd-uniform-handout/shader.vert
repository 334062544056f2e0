#version 300 es
in vec3 vertexPosition;
in vec3 vertexNormal;
uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;
out vec3 positionWorld;
out vec3 normalWorld;
void main() {
    positionWorld = (mMatrix * vec4(vertexPosition, 1.0)).xyz;
    normalWorld = transpose(inverse(mat3(mMatrix))) * vertexNormal;
    gl_Position = pMatrix * vMatrix * vec4(positionWorld, 1.0);
}
