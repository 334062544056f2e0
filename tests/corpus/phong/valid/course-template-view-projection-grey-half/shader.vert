#version 300 es
// A course template's vertex stage: one view-projection uniform
// (uViewProj = P * V, bound as "Projection Matrix*View Matrix").
in vec3 vertexPosition;
in vec3 vertexNormal;

uniform mat4 uModel;
uniform mat4 uViewProj;

out vec3 vPos;
out vec3 vNormal;

void main() {
    vec4 world = uModel * vec4(vertexPosition, 1.0);
    vPos = world.xyz;
    vNormal = transpose(inverse(mat3(uModel))) * vertexNormal;
    gl_Position = uViewProj * world;
}
