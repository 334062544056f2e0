#version 100
// Point and directional light.
precision highp float;
varying vec3 worldPosition;
varying vec3 worldNormal;
uniform vec3 cameraPosition;
uniform vec3 lightPosition;
uniform vec3 lightDirection;
uniform bool directionalLight;
uniform vec3 lightColor;
uniform vec3 objectColor;
uniform float ka;
uniform float kd;
uniform float ks;
uniform float shininess;
void main() {
    vec3 n = normalize(worldNormal);
    vec3 l;
    if (directionalLight) {
        l = normalize(lightDirection);
    } else {
        l = normalize(lightPosition - worldPosition);
    }
    vec3 v = normalize(cameraPosition - worldPosition);
    float nl = dot(n, l);
    vec3 r = normalize(2.0 * nl * n - l);
    float diffuse = kd * clamp(nl, 0.0, 1.0);
    float specular = ks * pow(clamp(dot(r, v), 0.0, 1.0), shininess);
    gl_FragColor = vec4((ka + diffuse) * objectColor * lightColor + specular * lightColor, 1.0);
}
