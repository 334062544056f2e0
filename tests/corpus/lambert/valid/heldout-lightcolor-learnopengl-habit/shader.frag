#version 300 es
precision mediump float;
in vec3 fragmentPositionWorld;
in vec3 fragmentNormalWorld;
uniform vec3 lightPosition;
uniform vec3 lightColor;     // white in ShaderLabWeb
uniform vec3 objectColor;
out vec4 fragColor;
void main() {
    vec3 norm = normalize(fragmentNormalWorld);
    vec3 lightDir = normalize(lightPosition - fragmentPositionWorld);
    float diff = max(dot(norm, lightDir), 0.0);
    vec3 diffuse = diff * lightColor;
    fragColor = vec4(diffuse * objectColor, 1.0);
}
