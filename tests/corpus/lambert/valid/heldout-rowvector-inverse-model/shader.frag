#version 300 es
precision highp float;
in vec3 vWorldPos;
in vec3 vWorldNormal;
uniform vec3 lightPosition;
uniform vec3 objectColor;
out vec4 fragColor;
void main() {
    vec3 n = vWorldNormal / length(vWorldNormal);
    vec3 d = lightPosition - vWorldPos;
    vec3 l = d / length(d);
    fragColor = vec4(objectColor * clamp(dot(l, n), 0.0, 1.0), 1.0);
}
