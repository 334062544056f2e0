#version 300 es
precision highp float;

in vec3 vPosWorld;
in vec3 vNormalWorld;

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
    vec3 norm = normalize(vNormalWorld);
    vec3 lightDir = directionalLight ? normalize(lightDirection) : normalize(lightPosition - vPosWorld);
    vec3 viewDir = normalize(cameraPosition - vPosWorld);
    vec3 reflectDir = reflect(-lightDir, norm);

    vec3 ambient = ka * lightColor;
    vec3 diffuse = kd * max(dot(norm, lightDir), 0.0) * lightColor;
    float specularStrength = 0.5;
    vec3 specular = specularStrength * ks * pow(max(dot(viewDir, reflectDir), 0.0), shininess) * lightColor;

    fragColor = vec4((ambient + diffuse) * objectColor + specular, 1.0);
}
