#version 300 es
in vec3 vertexPosition;
in vec3 vertexNormal;

uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;

out vec3 worldPosition;
out vec3 worldNormal;
out vec3 eyePosition;

void main() {
    vec4 p = mMatrix * vec4(vertexPosition, 1.0);
    worldPosition = p.xyz;
    worldNormal = normalize(transpose(inverse(mat3(mMatrix))) * vertexNormal);
    eyePosition = (inverse(vMatrix) * vec4(0.0, 0.0, 0.0, 1.0)).xyz;
    gl_Position = pMatrix * vMatrix * p;
}
