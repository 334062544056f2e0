#version 300 es
precision highp float;
in vec3 vPos;
in vec3 vToLight;
in vec3 vToEye;
uniform vec3 lightColor;
uniform vec3 objectColor;
uniform float ka;
uniform float kd;
uniform float ks;
uniform float shininess;
out vec4 fragColor;
vec3 crossp(vec3 a, vec3 b) { return a.yzx * b.zxy - a.zxy * b.yzx; }
void main() {
    vec3 n = normalize(crossp(dFdx(vPos), dFdy(vPos)));
    vec3 l = normalize(vToLight);
    vec3 v = normalize(vToEye);
    vec3 h = normalize(l + v);
    float nl = dot(n, l);
    float diff = nl > 0.0 ? nl : 0.0;
    float spec = 0.0;
    if (nl > 0.0) spec = pow(max(dot(n, h), 0.0), shininess);
    fragColor = vec4((ka + kd * diff) * objectColor * lightColor + ks * spec * lightColor, 1.0);
}
