#version 300 es
// three.js RawShaderMaterial, lit in view space with three's normalMatrix.
in vec3 position;
uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;

out vec3 vViewPosition;

void main() {
    vec4 viewPos = modelViewMatrix * vec4(position, 1.0);
    vViewPosition = viewPos.xyz;
    gl_Position = projectionMatrix * viewPos;
}
