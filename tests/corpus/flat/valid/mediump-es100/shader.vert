#version 100
// WebGL 1 style (attribute/varying, gl_FragColor) at the tutorials' mediump.
precision mediump float;
attribute vec3 vertexPosition;
uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;

varying vec3 worldPosition;

void main() {
    vec4 worldPos = mMatrix * vec4(vertexPosition, 1.0);
    worldPosition = worldPos.xyz;
    gl_Position = pMatrix * vMatrix * worldPos;
}
