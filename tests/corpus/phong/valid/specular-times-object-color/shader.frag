#version 300 es
// Valid alternative (an accepted variant): the specular term is multiplied by
// the surface colour objectColor * lightColor too, not by the light colour
// only. Written with helper functions. Point and directional light.
precision highp float;

in vec3 fragmentPositionWorld;
in vec3 fragmentNormalWorld;

uniform vec3 cameraPosition;
uniform vec3 lightPosition;
uniform vec3 lightDirection;
uniform bool directionalLight;
uniform vec3 lightColor;
uniform vec3 objectColor;
uniform float ka;
uniform float kd;
uniform float ks;
uniform float shininess;

out vec4 fragColor;

vec3 toLight(vec3 p) {
    return directionalLight ? normalize(lightDirection) : normalize(lightPosition - p);
}

float intensity(vec3 p, vec3 n) {
    vec3 l = toLight(p);
    vec3 v = normalize(cameraPosition - p);
    vec3 r = normalize(2.0 * dot(n, l) * n - l);
    return ka + kd * clamp(dot(n, l), 0.0, 1.0) + ks * pow(clamp(dot(r, v), 0.0, 1.0), shininess);
}

void main() {
    float I = intensity(fragmentPositionWorld, normalize(fragmentNormalWorld));
    fragColor = vec4(I * objectColor * lightColor, 1.0);
}
