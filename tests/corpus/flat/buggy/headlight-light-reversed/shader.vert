#version 300 es
// A headlight: the light sits on the camera.
in vec3 vertexPosition;
uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;

out vec3 worldPosition;

void main() {
    vec4 worldPos = mMatrix * vec4(vertexPosition, 1.0);
    worldPosition = worldPos.xyz;
    gl_Position = pMatrix * vMatrix * worldPos;
}
