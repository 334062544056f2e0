#version 300 es
// Task 5 (flat shading): one normal per face, from the screen-space derivatives.
precision highp float;

in vec3 vPosition;
in vec3 vNormal;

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
    // BUG: the derivatives of the interpolated normal, not of the position
    vec3 n = normalize(cross(dFdx(vNormal), dFdy(vNormal)));
    vec3 l = directionalLight ? normalize(lightDirection) : normalize(lightPosition - vPosition);
    vec3 v = normalize(cameraPosition - vPosition);
    vec3 h = normalize(l + v);

    float I_a = ka;
    float I_d = kd * clamp(dot(n, l), 0.0, 1.0);
    float I_s = ks * pow(clamp(dot(n, h), 0.0, 1.0), shininess);
    fragColor = vec4((I_a + I_d) * objectColor * lightColor + I_s * lightColor, 1.0);
}
