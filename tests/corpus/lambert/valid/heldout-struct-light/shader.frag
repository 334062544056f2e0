#version 300 es
precision mediump float;

struct Light {
    bool directional;
    vec3 position;    // point light, world space
    vec3 direction;   // directional light, towards the light
};

uniform Light light;
uniform vec3 objectColor;

in vec3 fragmentPositionWorld;
in vec3 fragmentNormalWorld;
out vec4 fragColor;

vec3 lightVector(Light li, vec3 p) {
    if (li.directional) return normalize(li.direction);
    return normalize(li.position - p);
}

void main() {
    vec3 N = normalize(fragmentNormalWorld);
    vec3 L = lightVector(light, fragmentPositionWorld);
    float lambert = clamp(dot(N, L), 0.0, 1.0);
    fragColor = vec4(lambert * objectColor, 1.0);
}
