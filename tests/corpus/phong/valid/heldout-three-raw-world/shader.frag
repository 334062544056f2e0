#version 300 es
precision highp float;
uniform vec3 cameraPosition;
uniform vec3 uLightPosition;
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
    vec3 N = normalize(vWorldNormal);
    vec3 L = normalize(uLightPosition - vWorldPosition);
    vec3 V = normalize(cameraPosition - vWorldPosition);
    vec3 R = reflect(-L, N);
    float d = clamp(dot(N, L), 0.0, 1.0);
    float s = pow(clamp(dot(R, V), 0.0, 1.0), uShininess);
    outColor = vec4((uKa + uKd * d) * uColor * uLightColor + uKs * s * uLightColor, 1.0);
}
