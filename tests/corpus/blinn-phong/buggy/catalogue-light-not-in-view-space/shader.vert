#version 300 es
in vec3 vertexPosition;
in vec3 vertexNormal;

uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;

out vec3 fragmentPositionView;
out vec3 fragmentNormalView;

void main() {
    mat4 modelView = vMatrix * mMatrix;
    vec4 positionView = modelView * vec4(vertexPosition, 1.0);
    fragmentPositionView = positionView.xyz;
    fragmentNormalView = transpose(inverse(mat3(modelView))) * vertexNormal;
    gl_Position = pMatrix * positionView;
}
