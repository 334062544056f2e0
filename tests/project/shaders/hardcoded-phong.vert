#version 300 es
// A ShaderLabWeb project written LearnOpenGL's way: its own uniform names,
// attached in the Uniforms tab.
in vec3 vertexPosition;
in vec3 vertexNormal;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;

out vec3 FragPos;
out vec3 Normal;

void main() {
    FragPos = vec3(model * vec4(vertexPosition, 1.0));
    Normal = mat3(transpose(inverse(model))) * vertexNormal;
    gl_Position = projection * view * vec4(FragPos, 1.0);
}
