#version 300 es
// Task 4 (Blinn-Phong), fragment stage: the half vector h = normalize(l + v)
// replaces the reflection vector. I_s = ks <n,h>^s.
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
    vec3 lightPos = lightPosition;
    if (directionalLight) lightPos = lightDirection;
    vec3 l = normalize(lightPos - p);  // BUG: a direction used as a point
    vec3 v = normalize(cameraPosition - p);

    float I_a = ka;
    float I_d = kd * clamp(dot(n, l), 0.0, 1.0);
    vec3 h = normalize(l + v);
    float I_s = ks * pow(clamp(dot(n, h), 0.0, 1.0), shininess);
    vec3 colour = (I_a + I_d) * objectColor * lightColor + I_s * lightColor;
    fragColor = vec4(colour, 1.0);
}
