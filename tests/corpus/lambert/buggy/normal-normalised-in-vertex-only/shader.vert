#version 300 es
// Lambert, vertex stage: world-space position and normal for the fragment stage.
in vec3 vertexPosition;
in vec3 vertexNormal;

uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;

out vec3 worldPos;
out vec3 worldNormal;

void main() {
    vec4 wp = mMatrix * vec4(vertexPosition, 1.0);
    worldPos = wp.xyz;
    mat3 normalMatrix = transpose(inverse(mat3(mMatrix)));
    worldNormal = normalize(normalMatrix * vertexNormal);  // normalised once, here
    gl_Position = pMatrix * vMatrix * wp;
}
