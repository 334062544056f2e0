#version 300 es
precision highp float;
#define NUM_LIGHTS 1
struct DirLight {
    vec3 direction;   // towards the light
    vec3 color;
};
struct Material {
    vec3 color;
    float ka;
    float kd;
    float ks;
    float shininess;
};
uniform DirLight lights[NUM_LIGHTS];
uniform Material material;
uniform vec3 cameraPosition;
in vec3 vPos;
in vec3 vNormal;
out vec4 fragColor;

vec3 shade(DirLight light, Material m, vec3 n, vec3 v) {
    vec3 l = normalize(light.direction);
    vec3 h = normalize(l + v);
    float diff = max(dot(n, l), 0.0);
    float spec = pow(max(dot(n, h), 0.0), m.shininess);
    return (m.ka + m.kd * diff) * m.color * light.color + m.ks * spec * light.color;
}

void main() {
    vec3 n = normalize(vNormal);
    vec3 v = normalize(cameraPosition - vPos);
    vec3 result = vec3(0.0);
    for (int i = 0; i < NUM_LIGHTS; ++i) {
        result += shade(lights[i], material, n, v);
    }
    fragColor = vec4(result, 1.0);
}
