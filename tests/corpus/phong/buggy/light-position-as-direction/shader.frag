#version 300 es
// Phong shading, fragment stage: ambient + diffuse + specular, with the light
// reflected about the renormalised interpolated normal.
precision highp float;

in vec3 v_position;
in vec3 v_normal;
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
    vec3 normal = normalize(v_normal);
    vec3 lightDir = directionalLight ? normalize(lightDirection)
                                    : normalize(lightPosition);  // BUG: a position, not a direction
    vec3 viewDir = normalize(cameraPosition - v_position);
    vec3 reflectDir = normalize(2.0 * dot(normal, lightDir) * normal - lightDir);

    vec3 ambient = ka * objectColor;
    vec3 diffuse = kd * max(dot(normal, lightDir), 0.0) * objectColor;
    vec3 specular = vec3(ks * pow(max(dot(reflectDir, viewDir), 0.0), shininess));
    vec3 result = (ambient + diffuse + specular) * lightColor;
    fragColor = vec4(result, 1.0);
}
