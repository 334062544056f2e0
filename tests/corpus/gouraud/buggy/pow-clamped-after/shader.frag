#version 300 es
// Task 2 (Gouraud Phong), fragment stage: the interpolated vertex colour.
precision highp float;

in vec3 vertexColor;
out vec4 fragColor;

void main() {
    fragColor = vec4(vertexColor, 1.0);
}
