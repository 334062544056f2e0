#version 300 es
// three.js RawShaderMaterial style, lighting in world space with
// cameraPosition. three.js's normalMatrix is the VIEW normal matrix
// (inverse transpose of modelViewMatrix's 3x3): the view rotation's transpose
// takes its result back to world space.
in vec3 position;
in vec3 normal;

uniform mat4 modelMatrix;
uniform mat4 modelViewMatrix;
uniform mat4 viewMatrix;
uniform mat4 projectionMatrix;
uniform mat3 normalMatrix;

out vec3 vWorldPosition;
out vec3 vWorldNormal;

void main() {
    vWorldPosition = (modelMatrix * vec4(position, 1.0)).xyz;
    vWorldNormal = normalMatrix * normal;  // BUG: normalMatrix gives view-space normals, not world-space ones
    gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
}
