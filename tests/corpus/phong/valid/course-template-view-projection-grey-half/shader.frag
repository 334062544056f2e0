#version 300 es
// The template's material: vec3 coefficients (a scalar semantic as a grey
// vec3) and the exponent stored halved ("Shininess/2").
precision highp float;

in vec3 vPos;
in vec3 vNormal;

uniform vec3 uEye;
uniform vec3 uLightPos;
uniform vec3 uLightColor;
uniform vec3 uObjectColor;
uniform vec3 material_ambient;
uniform vec3 material_diffuse;
uniform vec3 material_specular;
uniform float halfShininess;

out vec4 fragColor;

void main() {
    vec3 n = normalize(vNormal);
    vec3 l = normalize(uLightPos - vPos);
    vec3 v = normalize(uEye - vPos);
    vec3 r = reflect(-l, n);
    vec3 ambient = material_ambient * uObjectColor * uLightColor;
    vec3 diffuse = material_diffuse * max(dot(n, l), 0.0) * uObjectColor * uLightColor;
    vec3 specular = material_specular * pow(max(dot(r, v), 0.0), 2.0 * halfShininess) * uLightColor;
    fragColor = vec4(ambient + diffuse + specular, 1.0);
}
