#version 300 es
// Valid alternative: specular tinted by objectColor * lightColor and gated by
// <n,l> > 0; both lights.
precision highp float;

in vec3 fragmentPositionWorld;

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
    vec3 p = fragmentPositionWorld;
    vec3 tangentX = dFdx(p);
    vec3 tangentY = dFdy(p);
    vec3 n = normalize(cross(tangentX, tangentY));
    vec3 l;
    if (directionalLight) {
        l = normalize(lightDirection);
    } else {
        l = normalize(lightPosition - p);
    }
    vec3 v = normalize(cameraPosition - p);
    float nl = dot(n, l);
    float I_s = 0.0;
    if (nl > 0.0) I_s = ks * pow(clamp(dot(n, normalize(l + v)), 0.0, 1.0), shininess);
    vec3 surface = objectColor * lightColor;
    fragColor = vec4((ka + kd * clamp(nl, 0.0, 1.0) + I_s) * surface, 1.0);
}
