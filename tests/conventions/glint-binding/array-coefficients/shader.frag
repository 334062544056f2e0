#version 300 es
// Blinn-Phong with its coefficients in an array: elements bind by their GLSL
// names (--bind k[0]=Ambient), a whole array by its name.
precision highp float;

uniform float k[4];  // ka, kd, ks, shininess
uniform vec3 colors[2];  // object colour, light colour
uniform vec3 lightPosition;
uniform vec3 cameraPosition;

in vec3 fragmentPositionWorld;
in vec3 fragmentNormalWorld;

out vec4 fragColor;

void main() {
    vec3 p = fragmentPositionWorld;
    vec3 n = normalize(fragmentNormalWorld);
    vec3 l = normalize(lightPosition - p);
    vec3 v = normalize(cameraPosition - p);
    vec3 h = normalize(l + v);
    float I_d = k[1] * max(dot(n, l), 0.0);
    float I_s = dot(n, l) > 0.0 ? k[2] * pow(max(dot(n, h), 0.0), k[3]) : 0.0;
    fragColor = vec4((k[0] + I_d) * colors[0] * colors[1] + I_s * colors[1], 1.0);
}
