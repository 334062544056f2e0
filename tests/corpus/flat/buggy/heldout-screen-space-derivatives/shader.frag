#version 300 es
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
    // "slope of the primitive in screen space"
    vec3 screen = gl_FragCoord.xyz;
    vec3 n = normalize(cross(dFdx(screen), dFdy(screen)));
    vec3 p = fragmentPositionWorld;
    vec3 l = directionalLight ? normalize(lightDirection) : normalize(lightPosition - p);
    vec3 v = normalize(cameraPosition - p);
    vec3 h = normalize(l + v);
    float Id = kd * clamp(dot(n, l), 0.0, 1.0);
    float Is = ks * pow(clamp(dot(n, h), 0.0, 1.0), shininess);
    fragColor = vec4((ka + Id) * objectColor * lightColor + Is * lightColor, 1.0);
}
