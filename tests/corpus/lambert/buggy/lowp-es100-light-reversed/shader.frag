#version 100
precision lowp float;

varying vec3 worldPosition;
varying vec3 worldNormal;
uniform vec3 lightPosition;
uniform vec3 lightDirection;
uniform bool directionalLight;
uniform vec3 objectColor;

void main() {
    vec3 n = normalize(worldNormal);
    vec3 p = worldPosition;
    vec3 color;
    vec3 l = directionalLight ? normalize(-(lightDirection))
                              : normalize(p - lightPosition);
    float diffuse = clamp(dot(n, l), 0.0, 1.0);
    color = objectColor * diffuse;
    gl_FragColor = vec4(color, 1.0);
}
