#version 300 es
precision highp float;

in vec3 worldPosition;
in vec3 worldNormal;
uniform vec4 lightPosition;
uniform vec4 lightDirection;
uniform bool directionalLight;
uniform vec4 objectColor;
out vec4 fragColor;

void main() {
    vec3 n = normalize(worldNormal);
    vec3 p = worldPosition;
    vec3 color;
    vec3 l = directionalLight ? normalize(lightDirection.xyz)
                              : normalize(lightPosition.xyz - p);
    float diffuse = clamp(dot(n, l), 0.0, 1.0);
    color = objectColor.rgb * diffuse;
    fragColor = vec4(color, 1.0);
}
