#version 300 es
precision highp float;
in vec3 fragmentPositionWorld;
uniform vec3 cameraPosition;
uniform vec3 lightPosition;
uniform vec3 lightColor;
uniform vec3 objectColor;
uniform float ka;
uniform float kd;
uniform float ks;
uniform float shininess;
out vec4 fragColor;
void main() {
    vec3 tx = normalize(dFdx(fragmentPositionWorld));
    vec3 ty = normalize(dFdy(fragmentPositionWorld));
    vec3 n = normalize(cross(tx, ty));
    vec3 l = normalize(lightPosition - fragmentPositionWorld);
    vec3 v = normalize(cameraPosition - fragmentPositionWorld);
    vec3 h = normalize(l + v);
    float I_d = kd * clamp(dot(n, l), 0.0, 1.0);
    float I_s = ks * pow(clamp(dot(n, h), 0.0, 1.0), 4.0 * shininess);   // s' = 4s as in task 4
    fragColor = vec4((ka + I_d) * objectColor * lightColor + I_s * lightColor, 1.0);
}
