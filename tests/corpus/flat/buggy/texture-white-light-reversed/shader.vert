#version 300 es
// A diffuse map multiplies the object colour (checked with a white texture).
in vec3 vertexPosition;
in vec2 vertexTextureCoordinates;
uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;

out vec3 worldPosition;
out vec2 vUv;

void main() {
    vec4 worldPos = mMatrix * vec4(vertexPosition, 1.0);
    worldPosition = worldPos.xyz;
    vUv = vertexTextureCoordinates;
    gl_Position = pMatrix * vMatrix * worldPos;
}
