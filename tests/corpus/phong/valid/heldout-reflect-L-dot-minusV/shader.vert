#version 300 es
in vec3 vertexPosition;
in vec3 vertexNormal;
uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;
out vec3 p_w;
out vec3 n_w;
void main() {
    p_w = (mMatrix * vec4(vertexPosition, 1.0)).xyz;
    n_w = mat3(transpose(inverse(mMatrix))) * vertexNormal;
    gl_Position = pMatrix * vMatrix * vec4(p_w, 1.0);
}
