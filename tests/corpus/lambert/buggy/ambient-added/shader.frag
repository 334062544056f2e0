#version 300 es
// Lambert with a little ambient light
precision highp float;

in vec3 vPos;
in vec3 vNormal;

uniform vec3 lightPosition;
uniform vec3 lightDirection;
uniform bool directionalLight;
uniform vec3 objectColor;

out vec4 fragColor;

void main() {
    vec3 n = normalize(vNormal);
    vec3 l = directionalLight ? normalize(lightDirection) : normalize(lightPosition - vPos);
    float diffuse = max(dot(n, l), 0.0);
    vec3 ambient = 0.1 * objectColor;  // BUG: Lambert has no ambient term
    fragColor = vec4(ambient + diffuse * objectColor, 1.0);
}
