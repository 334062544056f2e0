#version 300 es
// WebGL2 Fundamentals' u_worldInverseTranspose, applied to vec4(normal, 0).
in vec3 vertexPosition;
in vec3 vertexNormal;
uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;
uniform mat4 u_worldInverseTranspose;

out vec3 worldPosition;
out vec3 worldNormal;

void main() {
    vec4 worldPos = mMatrix * vec4(vertexPosition, 1.0);
    worldPosition = worldPos.xyz;
    worldNormal = (u_worldInverseTranspose * vec4(vertexNormal, 0.0)).xyz;
    gl_Position = pMatrix * vMatrix * worldPos;
}
