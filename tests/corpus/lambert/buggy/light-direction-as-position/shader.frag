#version 300 es
// Lambert with one light vector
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
    vec3 toLight = (directionalLight ? lightDirection : lightPosition) - vPos;  // BUG: the direction as a point
    float I_d = clamp(dot(n, normalize(toLight)), 0.0, 1.0);
    fragColor = vec4(objectColor * I_d, 1.0);
}
