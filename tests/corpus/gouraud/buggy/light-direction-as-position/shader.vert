#version 300 es
// Gouraud: lighting per vertex
in vec3 vertexPosition;
in vec3 vertexNormal;

uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;
uniform vec3 cameraPosition;
uniform vec3 lightPosition;
uniform vec3 lightDirection;
uniform bool directionalLight;
uniform vec3 lightColor;
uniform vec3 objectColor;
uniform float ka;
uniform float kd;
uniform float ks;
uniform float shininess;

out vec3 vertexColor;

void main() {
    vec4 worldPos = mMatrix * vec4(vertexPosition, 1.0);
    vec3 N = normalize(transpose(inverse(mat3(mMatrix))) * vertexNormal);
    vec3 lightPos = directionalLight ? lightDirection : lightPosition;
    vec3 L = normalize(lightPos - worldPos.xyz);  // BUG: a direction is not a point
    vec3 V = normalize(cameraPosition - worldPos.xyz);
    vec3 R = reflect(-L, N);

    vec3 ambient = ka * lightColor * objectColor;
    vec3 diffuse = kd * max(dot(N, L), 0.0) * lightColor * objectColor;
    vec3 specular = ks * pow(max(dot(R, V), 0.0), shininess) * lightColor;
    vertexColor = ambient + diffuse + specular;
    gl_Position = pMatrix * vMatrix * worldPos;
}
