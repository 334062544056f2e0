#version 300 es
// The light position as three floats, the colour in 0-255, the light direction pointing away
// from the light and a premultiplied ambient colour.
in vec3 vertexPosition;
in vec3 vertexNormal;
uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;

out vec3 worldPosition;
out vec3 worldNormal;

void main() {
    vec4 worldPos = mMatrix * vec4(vertexPosition, 1.0);
    worldPosition = worldPos.xyz;
    worldNormal = transpose(inverse(mat3(mMatrix))) * vertexNormal;
    gl_Position = pMatrix * vMatrix * worldPos;
}
