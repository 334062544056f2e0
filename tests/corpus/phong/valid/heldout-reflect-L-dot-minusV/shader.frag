#version 300 es
precision highp float;
in vec3 p_w;
in vec3 n_w;
uniform vec3 lightDirection;     // towards the light
uniform vec3 cameraPosition;
uniform vec3 lightColor;
uniform vec3 objectColor;
uniform float ka;
uniform float kd;
uniform float ks;
uniform float shininess;
out vec4 fragColor;
void main() {
    vec3 n = normalize(n_w);
    vec3 incident = -normalize(lightDirection);        // direction the light travels
    vec3 toEye = normalize(cameraPosition - p_w);
    vec3 reflected = reflect(incident, n);             // = r
    float diffuse = clamp(dot(n, -incident), 0.0, 1.0);
    float specular = clamp(dot(reflected, toEye), 0.0, 1.0);
    vec3 color = ka * objectColor * lightColor;
    color += kd * diffuse * objectColor * lightColor;
    color += ks * pow(specular, shininess) * lightColor;
    fragColor = vec4(color, 1.0);
}
