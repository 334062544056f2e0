#version 300 es
// Phong with the light and the material in structs: members bind by their GLSL
// names (--bind light.position="Light Position").
precision highp float;

struct Light {
    vec3 position;
    vec3 color;
};
struct Material {
    vec3 color;
    float ka;
    float kd;
    float ks;
    float shininess;
};
uniform Light light;
uniform Material material;
uniform vec3 cameraPosition;

in vec3 fragmentPositionWorld;
in vec3 fragmentNormalWorld;

out vec4 fragColor;

void main() {
    vec3 p = fragmentPositionWorld;
    vec3 n = normalize(fragmentNormalWorld);
    vec3 l = normalize(light.position - p);
    vec3 v = normalize(cameraPosition - p);
    vec3 r = reflect(-l, n);
    float I_d = material.kd * max(dot(n, l), 0.0);
    float I_s = material.ks * pow(max(dot(r, v), 0.0), material.shininess);
    fragColor = vec4((material.ka + I_d) * material.color * light.color + I_s * light.color, 1.0);
}
