#version 300 es
precision highp float;

in vec3 v_pos;
in vec3 v_normal;

uniform vec3 uLightPos;
uniform vec3 uLightDir;
uniform bool uDirectional;
uniform vec4 uColor;

out vec4 outColor;

void main() {
    vec3 n = normalize(v_normal);
    vec3 l = uDirectional ? normalize(uLightDir) : normalize(uLightPos - v_pos);
    float lambert = clamp(dot(n, l), 0.0, 1.0);
    outColor = vec4(uColor.rgb * lambert, 1.0);
}
