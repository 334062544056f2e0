#version 300 es
precision highp float;

in vec3 worldPosition;
in vec3 worldNormal;
uniform float lightX;
uniform float lightY;
uniform float lightZ;
uniform vec3 lightDirFromLight; // points from the light into the scene
uniform bool directionalLight;
uniform vec3 objectColor255; // the colour picker's 0-255 values
out vec4 fragColor;

void main() {
    vec3 n = normalize(worldNormal);
    vec3 p = worldPosition;
    vec3 color;
    vec3 l = directionalLight ? normalize(lightDirFromLight)
                              : normalize(vec3(lightX, lightY, lightZ) - p);
    float diffuse = clamp(dot(n, l), 0.0, 1.0);
    color = (objectColor255 / 255.0) * diffuse;
    fragColor = vec4(color, 1.0);
}
