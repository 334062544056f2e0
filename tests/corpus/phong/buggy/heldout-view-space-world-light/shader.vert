#version 300 es
in vec3 vertexPosition;
in vec3 vertexNormal;

uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;

out vec3 vPosEye;
out vec3 vNormalEye;

void main() {
    mat4 mv = vMatrix * mMatrix;
    vec4 pe = mv * vec4(vertexPosition, 1.0);
    vPosEye = pe.xyz;
    vNormalEye = transpose(inverse(mat3(mv))) * vertexNormal;
    gl_Position = pMatrix * pe;
}
