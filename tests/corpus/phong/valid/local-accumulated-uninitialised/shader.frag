#version 300 es
// Phong per fragment, the three terms summed into a local colour that is
// never set to zero first: WebGL starts it at 0 (issue 24), GLSL leaves it
// undefined.
precision highp float;

in vec3 fragmentPositionWorld;
in vec3 fragmentNormalWorld;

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

out vec4 fragColor;

void main() {
    vec3 p = fragmentPositionWorld;
    vec3 n = normalize(fragmentNormalWorld);
    vec3 l = directionalLight ? normalize(lightDirection) : normalize(lightPosition - p);
    vec3 v = normalize(cameraPosition - p);
    vec3 r = reflect(-l, n);

    vec3 color;
    color += ka * objectColor * lightColor;
    color += kd * max(dot(n, l), 0.0) * objectColor * lightColor;
    color += ks * pow(max(dot(r, v), 0.0), shininess) * lightColor;
    fragColor = vec4(color, 1.0);
}
