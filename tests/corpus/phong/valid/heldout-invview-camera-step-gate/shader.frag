#version 300 es
precision highp float;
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

float phongSpecular(vec3 n, vec3 l, vec3 v, float s) {
    vec3 r = reflect(-l, n);
    return pow(max(dot(r, v), 0.0), s);
}

void main() {
    vec3 n = normalize(fragmentNormalWorld);
    vec3 l = normalize(directionalLight ? lightDirection : lightPosition - fragmentPositionWorld);
    vec3 v = normalize(cameraPositionWorld - fragmentPositionWorld);
    float ndl = dot(n, l);
    float Id = kd * max(ndl, 0.0);
    float Is = ks * step(0.0, ndl) * phongSpecular(n, l, v, shininess);   // no highlight on the unlit side
    fragColor = vec4((ka + Id) * objectColor * lightColor + Is * lightColor, 1.0);
}
