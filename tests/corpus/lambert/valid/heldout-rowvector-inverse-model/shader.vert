#version 300 es
in vec3 vertexPosition;
in vec3 vertexNormal;
uniform mat4 mMatrix;
uniform mat4 uInverseModel;
uniform mat4 vMatrix;
uniform mat4 pMatrix;
out vec3 vWorldPos;
out vec3 vWorldNormal;
void main() {
    vWorldPos = (mMatrix * vec4(vertexPosition, 1.0)).xyz;
    // n^T * M^-1  ==  (M^-1)^T * n : the row-vector product does the transpose for free
    vWorldNormal = (vec4(vertexNormal, 0.0) * uInverseModel).xyz;
    gl_Position = pMatrix * vMatrix * vec4(vWorldPos, 1.0);
}
