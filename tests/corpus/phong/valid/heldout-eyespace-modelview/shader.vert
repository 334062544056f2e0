#version 300 es
in vec3 vertexPosition;
in vec3 vertexNormal;
uniform mat4 uModelView;
uniform mat3 uNormalMatrix;     // view-space normal matrix
uniform mat4 pMatrix;
uniform mat4 vMatrix;
uniform vec3 lightPosition;     // world
out vec3 vEyePos;
out vec3 vEyeNormal;
out vec3 vEyeLight;
void main() {
    vec4 eye = uModelView * vec4(vertexPosition, 1.0);
    vEyePos = eye.xyz;
    vEyeNormal = uNormalMatrix * vertexNormal;
    vEyeLight = (vMatrix * vec4(lightPosition, 1.0)).xyz;   // constant; could be a uniform
    gl_Position = pMatrix * eye;
}
