#version 300 es
precision highp float;

in vec3 wPos;
in vec3 wNorm;

uniform vec3 lightPosition;
uniform vec3 lightDirection;
uniform bool directionalLight;
uniform vec3 objectColor;

out vec4 fragColor;

void main() {
    vec3 n = normalize(wNorm);
    vec3 l = directionalLight ? normalize(lightDirection) : normalize(lightPosition - wPos);
    // wrap the cosine into [0,1] so the back is not black (half lambert)
    float I = dot(n, l) * 0.5 + 0.5;
    fragColor = vec4(objectColor * I, 1.0);
}
