#version 300 es
precision highp float;

in vec3 vPosEye;
in vec3 vNormalEye;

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

out vec4 fragColor;

void main() {
    // eye space: camera sits at the origin
    vec3 N = normalize(vNormalEye);
    vec3 L = directionalLight ? normalize(lightDirection) : normalize(lightPosition - vPosEye);
    vec3 V = normalize(-vPosEye);
    vec3 R = reflect(-L, N);
    float diff = max(dot(N, L), 0.0);
    float spec = pow(max(dot(R, V), 0.0), shininess);
    vec3 color = (ka + kd * diff) * objectColor * lightColor + ks * spec * lightColor;
    fragColor = vec4(color, 1.0);
}
