#version 100
precision highp float;
varying vec3 worldPosition;
varying vec3 worldNormal;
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
void main() {
    vec3 n = normalize(worldNormal);
    vec3 l;
    if (directionalLight) l = normalize(lightDirection);
    else l = normalize(lightPosition - worldPosition);
    vec3 v = normalize(cameraPosition - worldPosition);
    vec3 h = normalize(l + v);
    float d = kd * clamp(dot(n, l), 0.0, 1.0);
    float s = ks * pow(clamp(dot(n, h), 0.0, 1.0), shininess);
    gl_FragColor = vec4((ka + d) * objectColor * lightColor + s * lightColor, 1.0);
}
