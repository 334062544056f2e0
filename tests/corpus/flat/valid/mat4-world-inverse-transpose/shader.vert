#version 300 es
// WebGL2 Fundamentals' u_worldInverseTranspose, applied to vec4(normal, 0).
in vec3 vertexPosition;
uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;

out vec3 worldPosition;

void main() {
    vec4 worldPos = mMatrix * vec4(vertexPosition, 1.0);
    worldPosition = worldPos.xyz;
    gl_Position = pMatrix * vMatrix * worldPos;
}
