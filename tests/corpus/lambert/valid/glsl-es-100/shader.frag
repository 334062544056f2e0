#version 100
precision highp float;
varying vec3 worldPosition;
varying vec3 worldNormal;
uniform vec3 lightPosition;
uniform vec3 objectColor;
void main() {
    vec3 n = normalize(worldNormal);
    vec3 l = normalize(lightPosition - worldPosition);
    gl_FragColor = vec4(objectColor * clamp(dot(n, l), 0.0, 1.0), 1.0);
}
