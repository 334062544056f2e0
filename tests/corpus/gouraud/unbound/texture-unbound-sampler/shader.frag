#version 300 es
precision highp float;

in vec3 vColor;
in vec2 vUv;
uniform sampler2D diffuseMap;
out vec4 fragColor;

void main() {
    fragColor = vec4(vColor * texture(diffuseMap, vUv).rgb, 1.0);
}
