#version 300 es
in vec3 vertexPosition;
in vec3 vertexNormal;

uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;

uniform vec3 lightPosition;
uniform vec3 lightDirection;
uniform bool directionalLight;
uniform vec3 objectColor;

out vec3 vertexColor;

void main() {
    vec4 positionWorld = mMatrix * vec4(vertexPosition, 1.0);
    vec3 p = positionWorld.xyz;
    vec3 n = normalize(transpose(inverse(mat3(mMatrix))) * vertexNormal);
    vec3 l = directionalLight ? normalize(lightDirection) : normalize(lightPosition - p);
    float I_d = clamp(dot(n, l), 0.0, 1.0);
    vertexColor = objectColor * I_d;
    gl_Position = pMatrix * vMatrix * positionWorld;
}
