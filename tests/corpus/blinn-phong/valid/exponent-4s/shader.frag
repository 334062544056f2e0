#version 300 es
// Valid alternative: the handout's s' = 4s heuristic for the Blinn-Phong exponent.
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
    vec3 n = normalize(fragmentNormalWorld);
    vec3 toLight = directionalLight ? lightDirection : lightPosition - fragmentPositionWorld;
    vec3 l = normalize(toLight);
    vec3 v = normalize(cameraPosition - fragmentPositionWorld);
    vec3 h = normalize(l + v);
    float I_a = ka;
    float I_d = kd * clamp(dot(n, l), 0.0, 1.0);
    float I_s = ks * pow(clamp(dot(h, n), 0.0, 1.0), 4.0 * shininess);
    vec3 color = (I_a + I_d) * objectColor * lightColor;
    color += I_s * lightColor;
    fragColor = vec4(color, 1.0);
}
