#version 300 es
precision highp float;
in vec3 vEyePos;
in vec3 vEyeNormal;
in vec3 vEyeLight;
uniform vec3 lightColor;
uniform vec3 objectColor;
uniform float ka;
uniform float kd;
uniform float ks;
uniform float shininess;
out vec4 fragColor;
void main() {
    vec3 N = normalize(vEyeNormal);
    vec3 L = normalize(vEyeLight - vEyePos);
    vec3 V = normalize(-vEyePos);              // the eye sits at the origin of eye space
    vec3 R = reflect(-L, N);
    float diff = max(dot(N, L), 0.0);
    float spec = pow(max(dot(R, V), 0.0), shininess);
    vec3 c = (ka + kd * diff) * objectColor * lightColor + ks * spec * lightColor;
    fragColor = vec4(c, 1.0);
}
