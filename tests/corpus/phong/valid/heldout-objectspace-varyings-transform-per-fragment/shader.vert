#version 300 es
in vec3 vertexPosition;
in vec3 vertexNormal;
uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;
out vec3 vObjPosition;
out vec3 vObjNormal;
void main() {
    vObjPosition = vertexPosition;    // object space; transformed per fragment
    vObjNormal = vertexNormal;
    gl_Position = pMatrix * vMatrix * mMatrix * vec4(vertexPosition, 1.0);
}
