#version 300 es
precision highp float;
in vec3 shadedColor;
out vec4 outColor;
void main() {
    outColor = vec4(shadedColor, 1.0);
}
