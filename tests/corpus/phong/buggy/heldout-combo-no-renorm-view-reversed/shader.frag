#version 300 es
precision highp float;

in vec3 p_w;
in vec3 n_w;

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
    vec3 l = directionalLight ? normalize(lightDirection) : normalize(lightPosition - p_w);
    vec3 viewDir = normalize(p_w - cameraPosition);
    vec3 r = reflect(-l, n_w);
    float d = clamp(dot(n_w, l), 0.0, 1.0);
    float s = pow(clamp(dot(r, viewDir), 0.0, 1.0), shininess);
    fragColor = vec4((ka + kd * d) * objectColor * lightColor + ks * s * lightColor, 1.0);
}
