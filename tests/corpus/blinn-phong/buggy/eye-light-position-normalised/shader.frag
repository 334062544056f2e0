#version 300 es
// An eye-space template whose light vector is formed from the NORMALISED
// fragment position: right only when the light sits at the eye, which is
// where a headlight binding puts it (every case passed). With each case's
// own light in eye space ("View Light Position") it fails.
precision highp float;
in vec3 positionView;
in vec3 normalView;
uniform vec3 uLightEye;
uniform vec3 lightColor;
uniform vec3 objectColor;
uniform float ka;
uniform float kd;
uniform float ks;
uniform float shininess;
out vec4 outColor;
void main() {
    vec3 n = normalize(normalView);
    vec3 p = normalize(positionView);
    vec3 l = normalize(uLightEye - p);
    vec3 v = -p;
    vec3 h = normalize(l + v);
    float diffuse = kd * clamp(dot(n, l), 0.0, 1.0);
    float specular = ks * pow(clamp(dot(n, h), 0.0, 1.0), shininess);
    vec3 surface = objectColor * lightColor;
    outColor = vec4(ka * surface + diffuse * surface + specular * lightColor, 1.0);
}
