#version 330 core
// LearnOpenGL style Blinn-Phong with everything baked in, the light too: a
// directional light from (-1, 1, 1), shininess 16, white light on grey.
out vec4 FragColor;

in VS_OUT {
    vec3 FragPos;
    vec3 Normal;
} fs_in;

uniform vec3 viewPos;

void main()
{
    const vec3 lightColor = vec3(1.0);
    const vec3 objectColor = vec3(0.7);
    vec3 lightDir = normalize(vec3(-1.0, 1.0, 1.0));

    vec3 normal = normalize(fs_in.Normal);
    float diff = max(dot(lightDir, normal), 0.0);
    vec3 viewDir = normalize(viewPos - fs_in.FragPos);
    vec3 halfwayDir = normalize(lightDir + viewDir);
    float spec = pow(max(dot(normal, halfwayDir), 0.0), 16.0);

    FragColor = vec4((0.1 + 0.9 * diff) * objectColor * lightColor + 0.5 * spec * lightColor, 1.0);
}
