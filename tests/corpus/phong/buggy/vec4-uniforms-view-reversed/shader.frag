#version 300 es
precision highp float;

in vec3 worldPosition;
in vec3 worldNormal;
uniform vec4 lightPosition;
uniform vec4 lightDirection;
uniform bool directionalLight;
uniform vec4 objectColor;
uniform vec4 lightColor;
uniform float ka;
uniform float kd;
uniform float ks;
uniform float shininess;
uniform vec4 cameraPosition;
out vec4 fragColor;

void main() {
    vec3 n = normalize(worldNormal);
    vec3 p = worldPosition;
    vec3 color;
    vec3 l = directionalLight ? normalize(lightDirection.xyz)
                              : normalize(lightPosition.xyz - p);
    vec3 v = normalize(p - cameraPosition.xyz);
    float diffuse = kd * clamp(dot(n, l), 0.0, 1.0);
    vec3 r = reflect(-l, n);
    float specular = ks * pow(clamp(dot(r, v), 0.0, 1.0), shininess);
    color = (ka + diffuse) * objectColor.rgb * lightColor.rgb + specular * lightColor.rgb;
    fragColor = vec4(color, 1.0);
}
