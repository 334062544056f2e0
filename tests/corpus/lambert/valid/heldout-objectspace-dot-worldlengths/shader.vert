#version 300 es
in vec3 vertexPosition;
in vec3 vertexNormal;
uniform mat4 mMatrix;
uniform mat4 uInverseModel;
uniform mat4 vMatrix;
uniform mat4 pMatrix;
uniform vec3 lightPosition;
out vec3 vNormalObj;
out vec3 vToLightObj;
void main() {
    // everything in object space: the light is brought in with M^-1
    vec3 lightObj = (uInverseModel * vec4(lightPosition, 1.0)).xyz;
    vNormalObj = vertexNormal;
    vToLightObj = lightObj - vertexPosition;     // affine in the position: interpolates exactly
    gl_Position = pMatrix * vMatrix * mMatrix * vec4(vertexPosition, 1.0);
}
