uniform vec3 uLightPosition;
varying vec3 vViewPosition;
varying vec3 vLightView;
void main() {
    vec4 mvPosition = modelViewMatrix * vec4(position, 1.0);
    vViewPosition = - mvPosition.xyz;
    vLightView = (viewMatrix * vec4(uLightPosition, 1.0)).xyz;
    gl_Position = projectionMatrix * mvPosition;
}
