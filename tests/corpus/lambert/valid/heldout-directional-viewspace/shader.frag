#version 300 es
precision highp float;

in vec3 vNormalView;

uniform mat4 vMatrix;
uniform vec3 lightDirection;   // world space, towards the light
uniform vec3 objectColor;

out vec4 fragColor;

void main() {
    // bring the light direction into eye space (w = 0: no translation)
    vec3 L = normalize((vMatrix * vec4(lightDirection, 0.0)).xyz);
    vec3 N = normalize(vNormalView);
    float NdotL = clamp(dot(N, L), 0.0, 1.0);
    fragColor = vec4(objectColor * NdotL, 1.0);
}
