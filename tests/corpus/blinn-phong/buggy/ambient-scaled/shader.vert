#version 300 es
// Blinn-Phong, vertex stage: position and normal in world space.
in vec3 vertexPosition;
in vec3 vertexNormal;

uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;

out vec3 fragPos;
out vec3 fragNormal;
void main() {
    vec4 worldPos = mMatrix * vec4(vertexPosition, 1.0);
    fragPos = worldPos.xyz;
    fragNormal = transpose(inverse(mat3(mMatrix))) * vertexNormal;
    gl_Position = pMatrix * vMatrix * worldPos;
}
