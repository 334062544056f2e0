#version 300 es
in vec3 vertexPosition;
in vec3 vertexNormal;

uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;

out vec3 fragPos;
out vec3 fragNormal;

void main()
{
    fragPos = vec3(mMatrix * vec4(vertexPosition, 1.0));
    fragNormal = mat3(transpose(inverse(mMatrix))) * vertexNormal;   // not normalised
    gl_Position = pMatrix * vMatrix * vec4(fragPos, 1.0);
}
