#version 300 es
in vec3 vertexPosition;
in vec3 vertexNormal;
uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;
out vec3 vP;
out vec3 vN;
void main() {
    mat3 m = mat3(mMatrix);
    // adjugate^T / det == inverse-transpose, written out with cross products
    mat3 cof = mat3(cross(m[1], m[2]), cross(m[2], m[0]), cross(m[0], m[1]));
    float det = dot(m[0], cross(m[1], m[2]));
    vP = (mMatrix * vec4(vertexPosition, 1.0)).xyz;
    vN = (cof * vertexNormal) / det;
    gl_Position = pMatrix * vMatrix * vec4(vP, 1.0);
}
