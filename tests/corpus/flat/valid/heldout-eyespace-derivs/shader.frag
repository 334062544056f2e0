#version 300 es
precision highp float;
in vec3 vEyePos;
uniform mat4 vMatrix;
uniform vec3 lightPosition;
uniform vec3 lightDirection;
uniform bool directionalLight;
uniform vec3 lightColor;
uniform vec3 objectColor;
uniform float ka;
uniform float kd;
uniform float ks;
uniform float shininess;
out vec4 fragColor;
void main() {
    vec3 N = normalize(cross(dFdx(vEyePos), dFdy(vEyePos)));    // face normal in eye space
    vec3 L = directionalLight
        ? normalize(mat3(vMatrix) * lightDirection)
        : normalize((vMatrix * vec4(lightPosition, 1.0)).xyz - vEyePos);
    vec3 V = normalize(-vEyePos);
    vec3 H = normalize(L + V);
    float diff = clamp(dot(N, L), 0.0, 1.0);
    float spec = pow(clamp(dot(N, H), 0.0, 1.0), shininess);
    fragColor = vec4((ka + kd * diff) * objectColor * lightColor + ks * spec * lightColor, 1.0);
}
