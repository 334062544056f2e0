#version 300 es
// Task 3 (Phong), fragment stage: the Phong model per fragment with the
// interpolated, renormalised normal. I_s = ks <r,v>^s.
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

void main() {
    vec3 p = fragmentPositionWorld;
    vec3 n = normalize(fragmentNormalWorld);
    vec3 toLight = directionalLight ? lightDirection : lightPosition - p;
    vec3 l = normalize(toLight);
    vec3 v = normalize(cameraPosition - p);

    float I_a = ka;
    float I_d = kd * clamp(dot(n, l), 0.0, 1.0);
    vec3 r = normalize(2.0 * dot(n, l) * n - l);
    float I_s = ks * pow(clamp(dot(r, v), 0.0, 1.0), shininess);
    fragColor = vec4((I_a + I_d) * objectColor * lightColor + I_s * lightColor, 1.0);
}
