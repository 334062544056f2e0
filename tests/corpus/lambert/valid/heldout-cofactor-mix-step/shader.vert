#version 300 es
in vec3 vertexPosition;
in vec3 vertexNormal;
uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;
out vec3 vP;
out vec3 vN;

// (M^-1)^T = cof(M) / det(M); the cofactor columns are cross products of M's columns
mat3 normalMatrixOf(mat3 m) {
    vec3 c0 = cross(m[1], m[2]);
    vec3 c1 = cross(m[2], m[0]);
    vec3 c2 = cross(m[0], m[1]);
    float det = dot(m[0], c0);
    return mat3(c0, c1, c2) / det;
}

void main() {
    vec4 p = mMatrix * vec4(vertexPosition, 1.0);
    vP = p.xyz;
    vN = normalMatrixOf(mat3(mMatrix)) * vertexNormal;
    gl_Position = pMatrix * vMatrix * p;
}
