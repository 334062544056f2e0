#version 300 es
precision highp float;

in vec3 worldPosition;
in vec3 worldNormal;
in vec3 vColor;
uniform vec3 lightPosition;
uniform vec3 lightDirection;
uniform bool directionalLight;
out vec4 fragColor;

void main() {
    vec3 n = normalize(worldNormal);
    vec3 l = directionalLight ? normalize(lightDirection)
                              : normalize(lightPosition - worldPosition);
    float diffuse = clamp(dot(n, l), 0.0, 1.0);
    fragColor = vec4(vColor * diffuse, 1.0);
}
