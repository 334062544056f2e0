#version 300 es
precision mediump float;

in vec3 posW;
in vec3 nrmW;

uniform vec3 lightPosition;
uniform vec3 lightDirection;
uniform bool directionalLight;
uniform vec3 objectColor;

out vec4 fragColor;

void main() {
    vec3 n = normalize(nrmW);
    // direction the light travels: from the light to the surface
    vec3 lightVec = directionalLight ? -normalize(lightDirection)
                                     : normalize(posW - lightPosition);
    float intensity = clamp(dot(n, lightVec), 0.0, 1.0);
    fragColor = vec4(objectColor * intensity, 1.0);
}
