#version 300 es
// Phong or Blinn-Phong by a bool, the object colour a vec3 "tint": both bound
// to constants (--bind blinn=true --bind tint=1,0.5,0).
precision highp float;

uniform bool blinn;
uniform vec3 tint;
uniform vec3 lightPosition;
uniform vec3 lightColor;
uniform vec3 cameraPosition;
uniform float ka;
uniform float kd;
uniform float ks;
uniform float shininess;

in vec3 fragmentPositionWorld;
in vec3 fragmentNormalWorld;

out vec4 fragColor;

void main() {
    vec3 p = fragmentPositionWorld;
    vec3 n = normalize(fragmentNormalWorld);
    vec3 l = normalize(lightPosition - p);
    vec3 v = normalize(cameraPosition - p);
    float base = blinn ? max(dot(n, normalize(l + v)), 0.0) : max(dot(reflect(-l, n), v), 0.0);
    float I_d = kd * max(dot(n, l), 0.0);
    float I_s = (blinn && dot(n, l) <= 0.0) ? 0.0 : ks * pow(base, shininess);
    fragColor = vec4((ka + I_d) * tint * lightColor + I_s * lightColor, 1.0);
}
