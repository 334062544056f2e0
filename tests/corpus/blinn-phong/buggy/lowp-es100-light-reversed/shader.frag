#version 100
precision lowp float;

varying vec3 worldPosition;
varying vec3 worldNormal;
uniform vec3 lightPosition;
uniform vec3 lightDirection;
uniform bool directionalLight;
uniform vec3 objectColor;
uniform vec3 lightColor;
uniform float ka;
uniform float kd;
uniform float ks;
uniform float shininess;
uniform vec3 cameraPosition;

void main() {
    vec3 n = normalize(worldNormal);
    vec3 p = worldPosition;
    vec3 color;
    vec3 l = directionalLight ? normalize(-(lightDirection))
                              : normalize(p - lightPosition);
    vec3 v = normalize(cameraPosition - p);
    float diffuse = kd * clamp(dot(n, l), 0.0, 1.0);
    vec3 h = normalize(l + v);
    float specular = ks * pow(clamp(dot(n, h), 0.0, 1.0), shininess);
    color = (ka + diffuse) * objectColor * lightColor + specular * lightColor;
    gl_FragColor = vec4(color, 1.0);
}
