#version 300 es
// three.js RawShaderMaterial style: three.js's attribute and matrix names;
// lighting in view space, where three.js's normalMatrix takes normals.
in vec3 position;
in vec3 normal;

uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
uniform mat3 normalMatrix;

out vec3 vViewPosition;
out vec3 vNormal;

void main() {
    vec4 mvPosition = modelViewMatrix * vec4(position, 1.0);
    vViewPosition = mvPosition.xyz;
    vNormal = normalMatrix * normal;
    gl_Position = projectionMatrix * mvPosition;
}
