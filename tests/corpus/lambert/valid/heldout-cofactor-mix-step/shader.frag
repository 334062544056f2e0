#version 300 es
precision highp float;
in vec3 vP;
in vec3 vN;
uniform vec3 lightPosition;
uniform vec3 lightDirection;
uniform bool directionalLight;
uniform vec3 objectColor;
out vec4 fragColor;
void main() {
    vec3 n = normalize(vN);
    vec3 l = normalize(mix(lightPosition - vP, lightDirection, float(directionalLight)));
    float d = dot(n, l);
    float I_d = mix(0.0, d, step(0.0, d));     // branch-free max(d, 0)
    fragColor = vec4(objectColor * I_d, 1.0);
}
