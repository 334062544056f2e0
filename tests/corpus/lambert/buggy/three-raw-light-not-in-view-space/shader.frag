#version 300 es
precision highp float;

in vec3 vViewPosition;
in vec3 vNormal;
uniform mat4 viewMatrix;
uniform vec3 uLightPosition;
uniform vec3 uLightDirection;
uniform bool uDirectional;
uniform vec3 uColor;
out vec4 fragColor;

void main() {
    vec3 n = normalize(vNormal);
    vec3 p = vViewPosition;
    vec3 color;
    vec3 l = uDirectional ? normalize(uLightDirection)
                          : normalize(uLightPosition - p);
    float diffuse = clamp(dot(n, l), 0.0, 1.0);
    color = uColor * diffuse;
    fragColor = vec4(color, 1.0);
}
