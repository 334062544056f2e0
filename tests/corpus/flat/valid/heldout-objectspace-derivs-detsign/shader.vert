#version 300 es
in vec3 vertexPosition;
uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;
out vec3 vObjPos;
out vec3 vWorldPos;
void main() {
    vObjPos = vertexPosition;
    vec4 w = mMatrix * vec4(vertexPosition, 1.0);
    vWorldPos = w.xyz;
    gl_Position = pMatrix * vMatrix * w;
}
