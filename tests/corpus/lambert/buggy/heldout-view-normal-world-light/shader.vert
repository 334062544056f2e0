#version 300 es
in vec3 vertexPosition;
in vec3 vertexNormal;

uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;

out vec3 fPosition;
out vec3 fNormal;

void main() {
    mat4 modelView = vMatrix * mMatrix;
    fPosition = (mMatrix * vec4(vertexPosition, 1.0)).xyz;
    fNormal = mat3(transpose(inverse(modelView))) * vertexNormal;   // "normal matrix" from the tutorial
    gl_Position = pMatrix * modelView * vec4(vertexPosition, 1.0);
}
