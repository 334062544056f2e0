#version 300 es
precision highp float;
in vec2 intensities;
uniform float ka;
uniform vec3 objectColor;
uniform vec3 lightColor;
out vec4 fragColor;
void main() {
    vec3 surface = objectColor * lightColor;
    fragColor = vec4((ka + intensities.x) * surface + intensities.y * lightColor, 1.0);
}
