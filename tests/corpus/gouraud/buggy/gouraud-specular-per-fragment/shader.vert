#version 300 es
// Gouraud: ambient and diffuse per vertex; the highlight (BUG) per fragment.
in vec3 vertexPosition;
in vec3 vertexNormal;

uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;
uniform vec3 lightPosition;
uniform vec3 lightDirection;
uniform bool directionalLight;
uniform vec3 lightColor;
uniform vec3 objectColor;
uniform float ka;
uniform float kd;

out vec3 vColor;
out vec3 vPos;
out vec3 vNormal;

void main() {
    vec4 world = mMatrix * vec4(vertexPosition, 1.0);
    vec3 n = normalize(mat3(transpose(inverse(mMatrix))) * vertexNormal);
    vec3 l = directionalLight ? normalize(lightDirection) : normalize(lightPosition - world.xyz);
    vColor = (ka + kd * max(dot(n, l), 0.0)) * objectColor * lightColor;
    vPos = world.xyz;
    vNormal = n;
    gl_Position = pMatrix * vMatrix * world;
}
