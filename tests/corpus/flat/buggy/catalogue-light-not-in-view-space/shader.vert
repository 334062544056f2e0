#version 300 es
in vec3 vertexPosition;

uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;

out vec3 fragmentPositionView;

void main() {
    vec4 positionView = vMatrix * mMatrix * vec4(vertexPosition, 1.0);
    fragmentPositionView = positionView.xyz;
    gl_Position = pMatrix * positionView;
}
