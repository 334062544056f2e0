#version 300 es
// Lambert lit from the NDC position
precision highp float;

in vec3 vPos;
in vec3 vNormal;

uniform vec3 lightPosition;
uniform vec3 lightDirection;
uniform bool directionalLight;
uniform vec3 objectColor;

out vec4 fragColor;

void main() {
    vec3 n = normalize(vNormal);
    vec3 l = directionalLight ? normalize(lightDirection) : normalize(lightPosition - vPos);
    fragColor = vec4(objectColor * max(dot(n, l), 0.0), 1.0);
}
