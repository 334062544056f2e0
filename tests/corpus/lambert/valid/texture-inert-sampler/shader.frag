#version 300 es
precision highp float;

in vec3 worldPosition;
in vec3 worldNormal;
in vec2 vUv;
uniform vec3 lightPosition;
uniform vec3 lightDirection;
uniform bool directionalLight;
uniform vec3 objectColor;
uniform sampler2D diffuseMap;
out vec4 fragColor;

void main() {
    vec3 n = normalize(worldNormal);
    vec3 p = worldPosition;
    vec3 color;
    vec3 l = directionalLight ? normalize(lightDirection)
                              : normalize(lightPosition - p);
    // Sampled but multiplied by 0: the texture cannot change the image, so glint
    // binds an inert white texture (with a warning) instead of "cannot check".
    vec3 albedo = objectColor + 0.0 * texture(diffuseMap, vUv).rgb;
    float diffuse = clamp(dot(n, l), 0.0, 1.0);
    color = albedo * diffuse;
    fragColor = vec4(color, 1.0);
}
