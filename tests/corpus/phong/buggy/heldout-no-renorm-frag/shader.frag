#version 300 es
precision mediump float;

in vec3 worldPosition;
in vec3 worldNormal;
in vec3 eyePosition;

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

vec3 getLightDir(vec3 p) {
    if (directionalLight) return normalize(lightDirection);
    return normalize(lightPosition - p);
}

float diffuseTerm(vec3 n, vec3 l) {
    return kd * max(dot(n, l), 0.0);
}

float specularTerm(vec3 n, vec3 l, vec3 v) {
    vec3 r = reflect(-l, n);
    return ks * pow(max(dot(r, v), 0.0), shininess);
}

void main() {
    vec3 n = worldNormal;   // already normalised in the vertex shader
    vec3 l = getLightDir(worldPosition);
    vec3 v = normalize(eyePosition - worldPosition);
    vec3 color = (ka + diffuseTerm(n, l)) * objectColor * lightColor
               + specularTerm(n, l, v) * lightColor;
    fragColor = vec4(color, 1.0);
}
