#version 100
// GLSL ES 1.00 with lowp floats.
precision lowp float;
attribute vec3 vertexPosition;
attribute vec3 vertexNormal;
uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;
uniform mat3 normalMatrix; // ES 1.00 has no inverse()

varying vec3 worldPosition;
varying vec3 worldNormal;

void main() {
    vec4 worldPos = mMatrix * vec4(vertexPosition, 1.0);
    worldPosition = worldPos.xyz;
    worldNormal = normalMatrix * vertexNormal;
    gl_Position = pMatrix * vMatrix * worldPos;
}
