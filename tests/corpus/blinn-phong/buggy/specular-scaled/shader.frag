#version 300 es
// Blinn-Phong, fragment stage, in eye space: the light is brought into eye
// space with vMatrix; the viewer is at the origin.
precision highp float;

in vec3 eyePos;
in vec3 eyeNormal;

uniform mat4 vMatrix;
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
    vec3 N = normalize(eyeNormal);
    vec3 L;
    if (directionalLight) {
        L = normalize(mat3(vMatrix) * lightDirection);
    } else {
        vec3 lightEye = (vMatrix * vec4(lightPosition, 1.0)).xyz;
        L = normalize(lightEye - eyePos);
    }
    vec3 V = normalize(-eyePos);
    vec3 H = normalize(L + V);

    vec3 ambient = ka * objectColor;
    vec3 diffuse = kd * clamp(dot(N, L), 0.0, 1.0) * objectColor;
    vec3 specular = vec3(0.5 * ks * pow(clamp(dot(N, H), 0.0, 1.0), shininess));  // BUG: halved
    fragColor = vec4((ambient + diffuse + specular) * lightColor, 1.0);
}
