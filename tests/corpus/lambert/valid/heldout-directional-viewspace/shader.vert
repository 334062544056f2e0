#version 300 es
in vec3 vertexPosition;
in vec3 vertexNormal;

uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;
uniform mat3 uViewNormalMatrix;   // transpose(inverse(mat3(V*M)))

out vec3 vNormalView;

void main() {
    vNormalView = uViewNormalMatrix * vertexNormal;
    gl_Position = pMatrix * vMatrix * mMatrix * vec4(vertexPosition, 1.0);
}
