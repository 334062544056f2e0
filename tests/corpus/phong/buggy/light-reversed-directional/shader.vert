#version 300 es
// Phong shading, vertex stage: world-space position and normal for the
// fragment stage.
in vec3 vertexPosition;
in vec3 vertexNormal;

uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;

out vec3 v_position;
out vec3 v_normal;
void main() {
    vec4 world = mMatrix * vec4(vertexPosition, 1.0);
    v_position = world.xyz;
    v_normal = mat3(transpose(inverse(mMatrix))) * vertexNormal;
    gl_Position = pMatrix * vMatrix * world;
}
