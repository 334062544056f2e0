#version 300 es
// three.js RawShaderMaterial, lit in view space with three's normalMatrix.
in vec3 position;
in vec3 normal;
uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
uniform mat3 normalMatrix;

out vec3 vViewPosition;
out vec3 vNormal;

void main() {
    vec4 viewPos = modelViewMatrix * vec4(position, 1.0);
    vViewPosition = viewPos.xyz;
    vNormal = normalMatrix * normal;
    gl_Position = projectionMatrix * viewPos;
}
