attribute vec3 vertexPosition;
attribute vec3 vertexNormal;

uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;
uniform mat3 normalMatrix;

varying vec3 v_pos;
varying vec3 v_normal;

void main() {
    vec4 wp = mMatrix * vec4(vertexPosition, 1.0);
    v_pos = wp.xyz;
    v_normal = normalMatrix * vertexNormal;
    gl_Position = pMatrix * vMatrix * wp;
}
