#version 300 es
in vec3 vertexPosition;
in vec3 vertexNormal;

uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;

out vec3 p_w;
out vec3 n_w;

void main() {
    vec4 p = mMatrix * vec4(vertexPosition, 1.0);
    p_w = p.xyz;
    n_w = normalize(transpose(inverse(mat3(mMatrix))) * vertexNormal);
    gl_Position = pMatrix * vMatrix * p;
}
