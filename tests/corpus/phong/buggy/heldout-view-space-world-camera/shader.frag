#version 300 es
precision highp float;

in vec3 posV;
in vec3 nrmV;
in vec3 lightPosV;
in vec3 lightDirV;

uniform vec3 cameraPosition;
uniform bool directionalLight;
uniform vec3 lightColor;
uniform vec3 objectColor;
uniform float ka;
uniform float kd;
uniform float ks;
uniform float shininess;

out vec4 fragColor;

void main() {
    vec3 n = normalize(nrmV);
    vec3 l = directionalLight ? normalize(lightDirV) : normalize(lightPosV - posV);
    vec3 v = normalize(cameraPosition - posV);
    vec3 r = reflect(-l, n);
    float Id = kd * clamp(dot(n, l), 0.0, 1.0);
    float Is = ks * pow(clamp(dot(r, v), 0.0, 1.0), shininess);
    fragColor = vec4((ka + Id) * objectColor * lightColor + Is * lightColor, 1.0);
}
