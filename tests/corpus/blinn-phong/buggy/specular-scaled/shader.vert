#version 300 es
// Blinn-Phong, vertex stage: everything in view (eye) space, where the camera
// sits at the origin.
in vec3 vertexPosition;
in vec3 vertexNormal;

uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;

out vec3 eyePos;
out vec3 eyeNormal;

void main() {
    mat4 modelView = vMatrix * mMatrix;
    vec4 p = modelView * vec4(vertexPosition, 1.0);
    eyePos = p.xyz;
    eyeNormal = transpose(inverse(mat3(modelView))) * vertexNormal;
    gl_Position = pMatrix * p;
}
