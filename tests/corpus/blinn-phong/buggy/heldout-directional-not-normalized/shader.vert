#version 300 es
in vec3 vertexPosition;
in vec3 vertexNormal;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;

out vec3 Pw;
out vec3 Nw;

void main() {
    vec4 w = model * vec4(vertexPosition, 1.0);
    Pw = w.xyz;
    Nw = transpose(inverse(mat3(model))) * vertexNormal;
    gl_Position = projection * view * w;
}
