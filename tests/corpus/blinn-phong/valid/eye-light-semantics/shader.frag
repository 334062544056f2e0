#version 300 es
// An eye-space template: the course hands the light in already in view space
// (uLightEye, uLightDirEye), and a switch says which kind it is.
precision highp float;
in vec3 positionView;
in vec3 normalView;
uniform vec3 uLightEye;
uniform vec3 uLightDirEye;
uniform bool uDirectional;
uniform vec3 lightColor;
uniform vec3 objectColor;
uniform float ka;
uniform float kd;
uniform float ks;
uniform float shininess;
out vec4 outColor;
void main() {
    vec3 n = normalize(normalView);
    vec3 l = uDirectional ? normalize(uLightDirEye) : normalize(uLightEye - positionView);
    vec3 v = normalize(-positionView);
    vec3 h = normalize(l + v);
    float diffuse = kd * clamp(dot(n, l), 0.0, 1.0);
    float specular = ks * pow(clamp(dot(n, h), 0.0, 1.0), shininess);
    vec3 surface = objectColor * lightColor;
    outColor = vec4(ka * surface + diffuse * surface + specular * lightColor, 1.0);
}
