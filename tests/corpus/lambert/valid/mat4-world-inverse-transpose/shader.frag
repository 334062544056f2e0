#version 300 es
precision highp float;

in vec3 worldPosition;
in vec3 worldNormal;
uniform vec3 lightPosition;
uniform vec3 lightDirection;
uniform bool directionalLight;
uniform vec3 objectColor;
out vec4 fragColor;

void main() {
    vec3 n = normalize(worldNormal);
    vec3 p = worldPosition;
    vec3 color;
    vec3 l = directionalLight ? normalize(lightDirection)
                              : normalize(lightPosition - p);
    float diffuse = clamp(dot(n, l), 0.0, 1.0);
    color = objectColor * diffuse;
    fragColor = vec4(color, 1.0);
}
