#version 300 es
precision mediump float;
in vec3 fragmentPositionWorld;
in vec3 fragmentNormalWorld;
in vec3 cameraPositionWorld;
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
    vec3 l = directionalLight ? normalize(lightDirection) : normalize(lightPosition - fragmentPositionWorld);
    vec3 v = normalize(cameraPositionWorld - fragmentPositionWorld);
    vec3 h = (l + v) / length(l + v);               // h = (l+v)/||l+v||
    float I_a = ka;
    float I_d = kd * clamp(dot(n, l), 0.0, 1.0);
    float I_s = ks * pow(clamp(dot(h, n), 0.0, 1.0), 4.0 * shininess);   // handout hint: s' = 4s
    fragColor = vec4((I_a + I_d) * objectColor * lightColor + I_s * lightColor, 1.0);
}
