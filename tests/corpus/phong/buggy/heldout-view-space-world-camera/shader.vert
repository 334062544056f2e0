#version 300 es
in vec3 vertexPosition;
in vec3 vertexNormal;

uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;
uniform vec3 lightPosition;
uniform vec3 lightDirection;

out vec3 posV;
out vec3 nrmV;
out vec3 lightPosV;
out vec3 lightDirV;

void main() {
    mat4 modelView = vMatrix * mMatrix;
    posV = (modelView * vec4(vertexPosition, 1.0)).xyz;
    nrmV = transpose(inverse(mat3(modelView))) * vertexNormal;
    lightPosV = (vMatrix * vec4(lightPosition, 1.0)).xyz;
    lightDirV = mat3(vMatrix) * lightDirection;
    gl_Position = pMatrix * vec4(posV, 1.0);
}
