#version 300 es
precision highp float;
in vec3 wPos;
in vec3 wNormal;
uniform vec3 lightPosition;
uniform vec3 lightDirection;
uniform bool directionalLight;
uniform vec3 objectColor;
out vec4 fragColor;

vec3 unit(vec3 v) { return v * inversesqrt(dot(v, v)); }

void main() {
    vec3 n = unit(wNormal);
    vec3 toLight = directionalLight ? lightDirection : (lightPosition - wPos);
    vec3 l = unit(toLight);
    fragColor = vec4(objectColor * max(dot(n, l), 0.), 1.);
}
