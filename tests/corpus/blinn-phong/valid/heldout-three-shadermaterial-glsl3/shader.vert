#version 300 es
uniform vec3 uLightPosition;
out vec3 vViewPosition;
out vec3 vNormal;
out vec3 vLightView;
void main() {
    vec4 mvPosition = modelViewMatrix * vec4(position, 1.0);
    vViewPosition = -mvPosition.xyz;
    vNormal = normalize(normalMatrix * normal);
    vLightView = (viewMatrix * vec4(uLightPosition, 1.0)).xyz;
    gl_Position = projectionMatrix * mvPosition;
}
