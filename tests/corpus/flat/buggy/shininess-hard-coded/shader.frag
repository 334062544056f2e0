#version 300 es
// flat shading with Blinn-Phong
precision highp float;

in vec3 fragmentPositionWorld;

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
    vec3 n = normalize(cross(dFdx(p), dFdy(p)));
    vec3 l = directionalLight ? normalize(lightDirection) : normalize(lightPosition - p);
    vec3 v = normalize(cameraPosition - p);

    float I_a = ka;
    float I_d = kd * clamp(dot(n, l), 0.0, 1.0);
    vec3 h = normalize(l + v);
    float I_s = ks * pow(clamp(dot(n, h), 0.0, 1.0), 20.0);  // BUG: fixed exponent
    fragColor = vec4((I_a + I_d) * objectColor * lightColor + I_s * lightColor, 1.0);
}
