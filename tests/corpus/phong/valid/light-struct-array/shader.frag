#version 300 es
// A multi-light template: an array of light structs, summed over the lights
// that are on. Checked with lights[0] as the case's light (--bind
// lights[0]=Light) and the other elements off (every member 0).
precision highp float;
in vec3 fragmentPositionWorld;
in vec3 fragmentNormalWorld;

struct Light {
    vec3 position;
    vec3 direction;
    bool isDirectional;
    vec3 color;
    bool enabled;
};
uniform Light lights[3];
uniform vec3 cameraPosition;
uniform vec3 objectColor;
uniform float ka;
uniform float kd;
uniform float ks;
uniform float shininess;
out vec4 fragColor;

vec3 shade(Light light, vec3 p, vec3 n, vec3 v) {
    vec3 l = light.isDirectional ? normalize(light.direction) : normalize(light.position - p);
    float I_d = kd * clamp(dot(n, l), 0.0, 1.0);
    vec3 r = reflect(-l, n);
    float I_s = ks * pow(clamp(dot(r, v), 0.0, 1.0), shininess);
    return (ka + I_d) * objectColor * light.color + I_s * light.color;
}

void main() {
    vec3 p = fragmentPositionWorld;
    vec3 n = normalize(fragmentNormalWorld);
    vec3 v = normalize(cameraPosition - p);
    vec3 c = vec3(0.0);
    for (int i = 0; i < 3; ++i)
        if (lights[i].enabled) c += shade(lights[i], p, n, v);
    fragColor = vec4(c, 1.0);
}
