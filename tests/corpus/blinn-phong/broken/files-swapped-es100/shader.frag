#version 100
// Valid alternative: WebGL 1 style GLSL ES 1.00. It has no inverse(), so the
// normal matrix comes from ShaderLabWeb's "Normal Matrix" attachment.
attribute vec3 vertexPosition;
attribute vec3 vertexNormal;
uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;
uniform mat3 normalMatrix;
varying vec3 worldPosition;
varying vec3 worldNormal;
void main() {
    vec4 p = mMatrix * vec4(vertexPosition, 1.0);
    worldPosition = p.xyz;
    worldNormal = normalMatrix * vertexNormal;
    gl_Position = pMatrix * vMatrix * p;
}
