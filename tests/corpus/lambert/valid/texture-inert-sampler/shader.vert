#version 300 es
// A diffuse map the fragment stage multiplies by 0 (see shader.frag).
in vec3 vertexPosition;
in vec3 vertexNormal;
in vec2 vertexTextureCoordinates;
uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;

out vec3 worldPosition;
out vec3 worldNormal;
out vec2 vUv;

void main() {
    vec4 worldPos = mMatrix * vec4(vertexPosition, 1.0);
    worldPosition = worldPos.xyz;
    worldNormal = transpose(inverse(mat3(mMatrix))) * vertexNormal;
    vUv = vertexTextureCoordinates;
    gl_Position = pMatrix * vMatrix * worldPos;
}
