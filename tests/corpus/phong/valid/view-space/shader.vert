#version 300 es
// Valid alternative: lighting in view space (the camera sits at the origin);
// the view transform is rigid, so every dot product is unchanged.
in vec3 vertexPosition;
in vec3 vertexNormal;
uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;
out vec3 positionView;
out vec3 normalView;
void main() {
    mat4 modelView = vMatrix * mMatrix;
    vec4 p = modelView * vec4(vertexPosition, 1.0);
    positionView = p.xyz;
    normalView = mat3(transpose(inverse(modelView))) * vertexNormal;
    gl_Position = pMatrix * p;
}
