#version 300 es
// Flat shading in eye space: the position and the normal in view coordinates.
in vec3 vertexPosition;
in vec3 vertexNormal;

uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;

out vec3 eyePos;
out vec3 eyeNormal;

void main() {
    mat4 mv = vMatrix * mMatrix;
    vec4 e = mv * vec4(vertexPosition, 1.0);
    eyePos = e.xyz;
    eyeNormal = normalize(mat3(transpose(inverse(mv))) * vertexNormal);
    gl_Position = pMatrix * e;
}
