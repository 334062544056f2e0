#version 300 es
precision highp float;
in vec3 positionWorld;
in vec3 normalWorld;
uniform vec3 lightPosition;
uniform vec3 objectColor;
uniform float kd;          // diffuse factor k_d (= 1 for Lambertian shading, handout eq. 1)
out vec4 fragColor;
void main() {
    vec3 n = normalize(normalWorld);
    vec3 l = normalize(lightPosition - positionWorld);
    float I_d = kd * clamp(dot(n, l), 0.0, 1.0);   // I_d = k_d <n, l>
    fragColor = vec4(I_d * objectColor, 1.0);
}
