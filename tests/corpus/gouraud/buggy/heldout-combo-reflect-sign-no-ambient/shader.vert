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
uniform float kd;
uniform float ks;
uniform float shininess;

out vec3 vColor;

void main() {
    vec4 wp = mMatrix * vec4(vertexPosition, 1.0);
    vec3 n = normalize(transpose(inverse(mat3(mMatrix))) * vertexNormal);
    vec3 toLight = directionalLight ? normalize(lightDirection) : normalize(lightPosition - wp.xyz);
    vec3 toEye = normalize(cameraPosition - wp.xyz);
    vec3 refl = reflect(toLight, n);
    float diff = kd * max(dot(n, toLight), 0.0);
    float spec = ks * pow(max(dot(refl, toEye), 0.0), shininess);
    vColor = diff * objectColor * lightColor + spec * lightColor;
    gl_Position = pMatrix * vMatrix * wp;
}
