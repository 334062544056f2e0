#version 300 es
// A course template's per-vertex colour: the object colour comes from an
// attribute no ShaderLabWeb mesh provides, bound with --bind aColor="Object Color".
in vec3 vertexPosition;
in vec3 vertexNormal;
in vec3 aColor;
uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;

out vec3 worldPosition;
out vec3 worldNormal;
out vec3 vColor;

void main() {
    vec4 worldPos = mMatrix * vec4(vertexPosition, 1.0);
    worldPosition = worldPos.xyz;
    worldNormal = transpose(inverse(mat3(mMatrix))) * vertexNormal;
    vColor = aColor;
    gl_Position = pMatrix * vMatrix * worldPos;
}
