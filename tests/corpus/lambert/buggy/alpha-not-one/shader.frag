#version 300 es
// Lambert with the cosine as alpha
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
    float I_d = max(dot(n, l), 0.0);
    fragColor = vec4(objectColor * I_d, I_d);  // BUG: the alpha follows the diffuse term
}
