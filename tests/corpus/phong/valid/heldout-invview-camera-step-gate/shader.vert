#version 300 es
in vec3 vertexPosition;
in vec3 vertexNormal;
uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;
out vec3 fragmentPositionWorld;
out vec3 fragmentNormalWorld;
out vec3 cameraPositionWorld;
void main() {
    vec4 pw = mMatrix * vec4(vertexPosition, 1.0);
    fragmentPositionWorld = pw.xyz;
    fragmentNormalWorld = transpose(inverse(mat3(mMatrix))) * vertexNormal;
    cameraPositionWorld = inverse(vMatrix)[3].xyz;    // the camera position is the inverse view matrix's translation column
    gl_Position = pMatrix * vMatrix * pw;
}
