#version 300 es
// the highlight per fragment
precision highp float;

in vec3 vColor;
in vec3 vPos;
in vec3 vNormal;

uniform vec3 cameraPosition;
uniform vec3 lightPosition;
uniform vec3 lightDirection;
uniform bool directionalLight;
uniform vec3 lightColor;
uniform float ks;
uniform float shininess;

out vec4 fragColor;

void main() {
    vec3 n = normalize(vNormal);
    vec3 l = directionalLight ? normalize(lightDirection) : normalize(lightPosition - vPos);
    vec3 v = normalize(cameraPosition - vPos);
    vec3 r = reflect(-l, n);
    float spec = ks * pow(max(dot(r, v), 0.0), shininess);  // BUG: per fragment
    fragColor = vec4(vColor + spec * lightColor, 1.0);
}
