#ifdef GL_ES
precision mediump float;
#endif
attribute vec3 vertexPosition;
attribute vec3 vertexNormal;
uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;
uniform mat3 uNMatrix;
varying vec3 vPosition;
varying vec3 vTransformedNormal;
void main(void) {
    vec4 mPosition = mMatrix * vec4(vertexPosition, 1.0);
    gl_Position = pMatrix * vMatrix * mPosition;
    vPosition = mPosition.xyz;
    vTransformedNormal = uNMatrix * vertexNormal;
}
