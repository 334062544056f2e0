#version 300 es
// Phong with LearnOpenGL's baked-in coefficients (ambient 0.1, diffuse 1,
// specular 0.5, exponent 32); lightPos has a plain value in the project.
precision highp float;

in vec3 FragPos;
in vec3 Normal;

uniform vec3 lightPos;
uniform vec3 viewPos;
uniform vec3 lightColor;
uniform vec3 objectColor;
uniform sampler2D previousFrame;

out vec4 fragColor;

void main() {
    vec3 norm = normalize(Normal);
    vec3 lightDir = normalize(lightPos - FragPos);
    float diff = max(dot(norm, lightDir), 0.0);
    vec3 viewDir = normalize(viewPos - FragPos);
    vec3 reflectDir = reflect(-lightDir, norm);
    float spec = pow(max(dot(viewDir, reflectDir), 0.0), 32.0);
    vec3 result = (0.1 + diff) * objectColor * lightColor + 0.5 * spec * lightColor;
    fragColor = vec4(result, 1.0);
}
