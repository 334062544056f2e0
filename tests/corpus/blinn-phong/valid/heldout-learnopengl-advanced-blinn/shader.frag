#version 300 es
precision mediump float;
out vec4 FragColor;

// (VS_OUT block flattened for GLSL ES 3.00)
in vec3 FragPos;
in vec3 Normal;

uniform vec3 lightPos;
uniform vec3 viewPos;
uniform vec3 lightColor;
uniform vec3 objectColor;
uniform float ka;
uniform float kd;
uniform float ks;
uniform float shininess;

void main()
{
    vec3 color = objectColor;
    // ambient
    vec3 ambient = ka * color;
    // diffuse
    vec3 lightDir = normalize(lightPos - FragPos);
    vec3 normal = normalize(Normal);
    float diff = max(dot(lightDir, normal), 0.0);
    vec3 diffuse = kd * diff * color;
    // specular
    vec3 viewDir = normalize(viewPos - FragPos);
    vec3 halfwayDir = normalize(lightDir + viewDir);
    float spec = pow(max(dot(normal, halfwayDir), 0.0), shininess);
    vec3 specular = vec3(ks) * spec;
    FragColor = vec4((ambient + diffuse + specular) * lightColor, 1.0);
}
