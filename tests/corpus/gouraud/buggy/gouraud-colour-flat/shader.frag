#version 300 es
// Gouraud shading, fragment stage: the colour computed per vertex.
precision highp float;

flat in vec3 color;
out vec4 fragColor;

void main() {
    fragColor = vec4(color, 1.0);
}
