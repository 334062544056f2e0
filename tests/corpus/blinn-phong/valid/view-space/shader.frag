#version 300 es
precision highp float;
in vec3 positionView;
in vec3 normalView;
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
out vec4 outColor;
void main() {
    vec3 n = normalize(normalView);
    vec3 l = directionalLight ? normalize(mat3(vMatrix) * lightDirection)
                              : normalize((vMatrix * vec4(lightPosition, 1.0)).xyz - positionView);
    vec3 v = normalize(-positionView);
    vec3 h = normalize(l + v);
    float diffuse = kd * clamp(dot(n, l), 0.0, 1.0);
    float specular = ks * pow(clamp(dot(n, h), 0.0, 1.0), shininess);
    vec3 surface = objectColor * lightColor;
    outColor = vec4(ka * surface + diffuse * surface + specular * lightColor, 1.0);
}
