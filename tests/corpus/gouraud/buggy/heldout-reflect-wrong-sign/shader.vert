#version 300 es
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

out vec3 vColor;

void main() {
    vec4 worldPos = mMatrix * vec4(vertexPosition, 1.0);
    vec3 N = normalize(transpose(inverse(mat3(mMatrix))) * vertexNormal);
    vec3 L = directionalLight ? normalize(lightDirection) : normalize(lightPosition - worldPos.xyz);
    vec3 V = normalize(cameraPosition - worldPos.xyz);
    vec3 R = reflect(L, N);

    float Id = kd * clamp(dot(N, L), 0.0, 1.0);
    float Is = ks * pow(clamp(dot(R, V), 0.0, 1.0), shininess);
    vColor = (ka + Id) * objectColor * lightColor + Is * lightColor;
    gl_Position = pMatrix * vMatrix * worldPos;
}
