#version 300 es
precision highp float;

in vec3 ambient;
in vec3 diffuse;
in vec3 specular;
out vec4 fragColor;

void main() {
    fragColor = vec4(ambient + diffuse + specular, 1.0);
}
