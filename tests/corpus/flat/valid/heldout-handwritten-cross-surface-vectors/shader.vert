#version 300 es
in vec3 vertexPosition;
uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;
uniform vec3 lightPosition;
uniform vec3 cameraPosition;
out vec3 vPos;
out vec3 vToLight;
out vec3 vToEye;
void main() {
    vec3 p = (mMatrix * vec4(vertexPosition, 1.0)).xyz;
    vPos = p;
    vToLight = lightPosition - p;     // affine in p: interpolates exactly
    vToEye = cameraPosition - p;
    gl_Position = pMatrix * vMatrix * vec4(p, 1.0);
}
