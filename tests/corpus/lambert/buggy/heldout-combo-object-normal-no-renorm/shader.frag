#version 300 es
precision highp float;

in vec3 vPos;
in vec3 vNormal;

uniform vec3 lightPosition;
uniform vec3 lightDirection;
uniform bool directionalLight;
uniform vec3 objectColor;

out vec4 fragColor;

void main() {
    vec3 L = directionalLight ? normalize(lightDirection) : normalize(lightPosition - vPos);
    float NdotL = max(dot(vNormal, L), 0.0);
    fragColor = vec4(objectColor * NdotL, 1.0);
}
