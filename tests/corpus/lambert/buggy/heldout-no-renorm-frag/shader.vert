#version 300 es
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
    mat3 normalMat = transpose(inverse(mat3(mMatrix)));
    // normalise once here so the fragment shader doesn't have to
    worldNormal = normalize(normalMat * vertexNormal);
    gl_Position = pMatrix * vMatrix * wp;
}
