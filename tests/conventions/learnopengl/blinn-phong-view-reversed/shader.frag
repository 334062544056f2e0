#version 330 core
// LearnOpenGL "Advanced Lighting" (Blinn-Phong): the light and object colours
// are hard-coded, the material coefficients too; only the light position,
// the camera position and the exponent are uniforms.
out vec4 FragColor;

in VS_OUT {
    vec3 FragPos;
    vec3 Normal;
} fs_in;

uniform vec3 lightPos;
uniform vec3 viewPos;
uniform float shininess;

void main()
{
    vec3 lightColor = vec3(1.0);
    vec3 objectColor = vec3(1.0, 0.5, 0.31);

    vec3 ambient = 0.05 * lightColor;

    vec3 normal = normalize(fs_in.Normal);
    vec3 lightDir = normalize(lightPos - fs_in.FragPos);
    float diff = max(dot(lightDir, normal), 0.0);
    vec3 diffuse = 0.8 * diff * lightColor;

    vec3 viewDir = normalize(fs_in.FragPos - viewPos);  // BUG: points away from the camera
    vec3 halfwayDir = normalize(lightDir + viewDir);
    float spec = pow(max(dot(normal, halfwayDir), 0.0), shininess);
    vec3 specular = 0.3 * spec * lightColor;

    FragColor = vec4((ambient + diffuse) * objectColor + specular, 1.0);
}
