#version 300 es
// flat shading: pass the world position, the normal comes from derivatives
in vec3 vertexPosition;

uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;

out vec3 fragmentPositionWorld;

void main() {
    vec4 positionWorld = mMatrix * vec4(vertexPosition, 1.0);
    fragmentPositionWorld = positionWorld.xyz;
    gl_Position = pMatrix * vMatrix * positionWorld;
}
