#version 300 es
// Valid alternative: all lighting in view space (the view transform is rigid, so
// angles and unit lengths are the same as in world space). The camera sits at the origin.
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
    normalView = transpose(inverse(mat3(modelView))) * vertexNormal;
    gl_Position = pMatrix * p;
}
