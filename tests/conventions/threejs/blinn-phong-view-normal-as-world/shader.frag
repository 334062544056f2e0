#version 300 es
// Blinn-Phong in world space; point or directional light.
precision highp float;

uniform vec3 cameraPosition;
uniform bool uDirectional;
uniform vec3 uLightPosition;
uniform vec3 uLightDirection;
uniform vec3 uLightColor;
uniform vec3 uColor;
uniform float uKa;
uniform float uKd;
uniform float uKs;
uniform float uShininess;

in vec3 vWorldPosition;
in vec3 vWorldNormal;

out vec4 outColor;

void main() {
    vec3 n = normalize(vWorldNormal);
    vec3 l = uDirectional ? normalize(uLightDirection) : normalize(uLightPosition - vWorldPosition);
    vec3 v = normalize(cameraPosition - vWorldPosition);
    vec3 h = normalize(l + v);
    float Id = uKd * clamp(dot(n, l), 0.0, 1.0);
    float Is = dot(n, l) > 0.0 ? uKs * pow(max(dot(n, h), 0.0), uShininess) : 0.0;
    outColor = vec4((uKa + Id) * uColor * uLightColor + Is * uLightColor, 1.0);
}
