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
    vec4 p = mMatrix * vec4(vertexPosition, 1.0);
    vec3 n = normalize(transpose(inverse(mat3(mMatrix))) * vertexNormal);
    vec3 l = directionalLight ? normalize(lightDirection) : normalize(lightPosition - p.xyz);
    vec3 v = normalize(cameraPosition - p.xyz);
    vec3 r = reflect(-l, n);

    // "I_a and I_d are normalized to sum up to 1"
    float sum = ka + kd;
    float Ia = ka / sum;
    float Id = (kd / sum) * clamp(dot(n, l), 0.0, 1.0);
    float Is = ks * pow(clamp(dot(r, v), 0.0, 1.0), shininess);
    vColor = (Ia + Id) * objectColor * lightColor + Is * lightColor;
    gl_Position = pMatrix * vMatrix * p;
}
