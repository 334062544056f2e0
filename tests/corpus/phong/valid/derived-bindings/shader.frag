#version 300 es
precision highp float;

in vec3 worldPosition;
in vec3 worldNormal;
uniform float lightX;
uniform float lightY;
uniform float lightZ;
uniform vec3 lightDirFromLight; // points from the light into the scene
uniform bool directionalLight;
uniform vec3 objectColor255; // the colour picker's 0-255 values
uniform vec3 lightColor;
uniform vec3 ambientColor; // ka * objectColor * lightColor, premultiplied
uniform float kd;
uniform float ks;
uniform float shininess;
uniform vec3 cameraPosition;
out vec4 fragColor;

void main() {
    vec3 n = normalize(worldNormal);
    vec3 p = worldPosition;
    vec3 color;
    vec3 l = directionalLight ? normalize(-lightDirFromLight)
                              : normalize(vec3(lightX, lightY, lightZ) - p);
    vec3 v = normalize(cameraPosition - p);
    float diffuse = kd * clamp(dot(n, l), 0.0, 1.0);
    vec3 r = reflect(-l, n);
    float specular = ks * pow(clamp(dot(r, v), 0.0, 1.0), shininess);
    color = ambientColor + diffuse * (objectColor255 / 255.0) * lightColor + specular * lightColor;
    fragColor = vec4(color, 1.0);
}
