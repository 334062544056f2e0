#version 300 es
in vec3 vertexPosition;
in vec3 vertexNormal;
uniform mat4 mMatrix, vMatrix, pMatrix;
uniform mat3 normalMatrix;
out vec3 wPos;
out vec3 wNormal;
void main() {
    vec4 w = mMatrix * vec4(vertexPosition, 1.0);
    wPos = w.xyz;
    wNormal = normalMatrix * vertexNormal;
    gl_Position = pMatrix * (vMatrix * w);
}
