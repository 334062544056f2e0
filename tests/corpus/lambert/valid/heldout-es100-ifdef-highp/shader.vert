#version 100
attribute vec3 vertexPosition;
attribute vec3 vertexNormal;

uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;
uniform mat3 uNormalMatrix;

varying vec3 vPosW;
varying vec3 vNormW;

void main(void) {
    vec4 posW = mMatrix * vec4(vertexPosition, 1.0);
    vPosW = posW.xyz;
    vNormW = normalize(uNormalMatrix * vertexNormal);
    gl_Position = pMatrix * vMatrix * posW;
}
