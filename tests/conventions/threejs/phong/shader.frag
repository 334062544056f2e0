#version 300 es
// Phong in view space; the light is given in world space and moved into view
// space with viewMatrix.
precision highp float;

uniform mat4 viewMatrix;
uniform vec3 pointLightPosition;
uniform vec3 pointLightColor;
uniform vec3 diffuse;
uniform float ambientStrength;
uniform float diffuseStrength;
uniform float specularStrength;
uniform float shininess;

in vec3 vViewPosition;
in vec3 vNormal;

out vec4 outColor;

void main() {
    vec3 lightView = (viewMatrix * vec4(pointLightPosition, 1.0)).xyz;
    vec3 n = normalize(vNormal);
    vec3 l = normalize(lightView - vViewPosition);
    vec3 v = normalize(-vViewPosition);
    vec3 r = reflect(-l, n);
    float Id = diffuseStrength * max(dot(n, l), 0.0);
    float Is = specularStrength * pow(max(dot(r, v), 0.0), shininess);
    outColor = vec4((ambientStrength + Id) * diffuse * pointLightColor + Is * pointLightColor, 1.0);
}
