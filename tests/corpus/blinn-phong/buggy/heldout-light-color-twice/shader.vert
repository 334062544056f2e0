#version 300 es
in vec3 vertexPosition;
in vec3 vertexNormal;

uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;

out vec3 fragPosition;
out vec3 fragNormal;

void main() {
    vec4 world = mMatrix * vec4(vertexPosition, 1.0);
    fragPosition = world.xyz;
    fragNormal = transpose(inverse(mat3(mMatrix))) * vertexNormal;
    gl_Position = pMatrix * vMatrix * world;
}
