#version 300 es
in vec3 vertexPosition;
in vec3 vertexNormal;
uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;
out vec3 vPos;
out vec3 vSmoothNormal;
void main() {
    vec4 w = mMatrix * vec4(vertexPosition, 1.0);
    vPos = w.xyz;
    vSmoothNormal = transpose(inverse(mat3(mMatrix))) * vertexNormal;   // only used for orientation
    gl_Position = pMatrix * vMatrix * w;
}
