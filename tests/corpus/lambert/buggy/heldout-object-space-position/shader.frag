#version 300 es
precision mediump float;

in vec3 position;
in vec3 normal;

uniform vec3 lightPosition;
uniform vec3 lightDirection;
uniform bool directionalLight;
uniform vec3 objectColor;

out vec4 fragColor;

void main() {
    vec3 n = normalize(normal);
    vec3 l;
    if (directionalLight) l = normalize(lightDirection);
    else l = normalize(lightPosition - position);
    fragColor = vec4(objectColor * clamp(dot(n, l), 0.0, 1.0), 1.0);
}
