#version 300 es
precision highp float;

in vec3 worldPosition;
in vec3 worldNormal;
in vec2 vUv;
uniform vec3 lightPosition;
uniform vec3 lightDirection;
uniform bool directionalLight;
uniform vec3 lightColor;
uniform float ka;
uniform float kd;
uniform float ks;
uniform float shininess;
uniform vec3 cameraPosition;
uniform sampler2D albedoMap;
out vec4 fragColor;

void main() {
    vec3 n = normalize(worldNormal);
    vec3 p = worldPosition;
    vec3 color;
    vec3 l = directionalLight ? normalize(lightDirection)
                              : normalize(lightPosition - p);
    vec3 albedo = texture(albedoMap, vUv).rgb;  // no objectColor: the texture is it
    vec3 v = normalize(cameraPosition - p);
    float diffuse = kd * clamp(dot(n, l), 0.0, 1.0);
    vec3 r = reflect(-l, n);
    float specular = ks * pow(clamp(dot(r, v), 0.0, 1.0), shininess);
    color = (ka + diffuse) * albedo * lightColor + specular * lightColor;
    fragColor = vec4(color, 1.0);
}
