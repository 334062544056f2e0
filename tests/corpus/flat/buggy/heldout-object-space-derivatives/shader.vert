#version 300 es
in vec3 vertexPosition;

uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;

out vec3 localPos;
out vec3 worldPos;

void main() {
    localPos = vertexPosition;
    worldPos = (mMatrix * vec4(vertexPosition, 1.0)).xyz;
    gl_Position = pMatrix * vMatrix * vec4(worldPos, 1.0);
}
