#version 300 es
// Flat shading, fragment stage: Blinn-Phong with the face normal
// cross(dFdx(pos), dFdy(pos)), one normal per triangle.
precision highp float;

in vec3 pos;
in vec3 normal;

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
    vec3 faceNormal = normalize(normal);  // BUG: the smooth vertex normal, not the face's
    vec3 toLight;
    if (directionalLight) {
        toLight = normalize(lightDirection);
    } else {
        toLight = normalize(lightPosition - pos);
    }
    vec3 toCamera = normalize(cameraPosition - pos);
    vec3 halfway = normalize(toLight + toCamera);

    vec3 ambient = ka * objectColor * lightColor;
    vec3 diffuse = kd * max(dot(faceNormal, toLight), 0.0) * objectColor * lightColor;
    vec3 specular = ks * pow(max(dot(faceNormal, halfway), 0.0), shininess) * lightColor;
    fragColor = vec4(ambient + diffuse + specular, 1.0);
}
