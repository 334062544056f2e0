#version 300 es
in vec3 vertexPosition;
in vec3 vertexNormal;

uniform mat4 uModel;
uniform mat4 uView;
uniform mat4 uProj;

out vec3 v_pos;
out vec3 v_normal;

void main() {
    vec4 world = uModel * vec4(vertexPosition, 1.0);
    v_pos = world.xyz;
    v_normal = vertexNormal;   // same as in assignment 3
    gl_Position = uProj * uView * world;
}
