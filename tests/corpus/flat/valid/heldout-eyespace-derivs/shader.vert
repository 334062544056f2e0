#version 300 es
in vec3 vertexPosition;
uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;
out vec3 vEyePos;
void main() {
    vec4 eye = vMatrix * mMatrix * vec4(vertexPosition, 1.0);
    vEyePos = eye.xyz;
    gl_Position = pMatrix * eye;
}
