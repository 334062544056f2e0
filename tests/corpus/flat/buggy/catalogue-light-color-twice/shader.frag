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
    vec3 p = fragmentPositionWorld;
    vec3 n = normalize(cross(dFdx(p), dFdy(p)));
    vec3 l = directionalLight ? normalize(lightDirection) : normalize(lightPosition - p);
    vec3 v = normalize(cameraPosition - p);

    vec3 ambient = ka * lightColor;
    vec3 diffuse = kd * clamp(dot(n, l), 0.0, 1.0) * lightColor;
    vec3 h = normalize(l + v);
    vec3 specular = ks * pow(clamp(dot(n, h), 0.0, 1.0), shininess) * lightColor;
    fragColor = vec4((ambient + diffuse) * objectColor * lightColor + specular, 1.0);
}
