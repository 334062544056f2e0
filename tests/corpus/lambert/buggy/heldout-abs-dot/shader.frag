#version 300 es
precision highp float;

in vec3 vWorldPos;
in vec3 vWorldNormal;

uniform vec3 lightPosition;
uniform vec3 lightDirection;
uniform bool directionalLight;
uniform vec3 objectColor;

out vec4 fragColor;

float lambert(vec3 n, vec3 l) {
    // two-sided so faces pointing away are not pitch black
    return abs(dot(n, l));
}

void main() {
    vec3 n = normalize(vWorldNormal);
    vec3 l = directionalLight ? normalize(lightDirection) : normalize(lightPosition - vWorldPos);
    fragColor = vec4(objectColor * lambert(n, l), 1.0);
}
