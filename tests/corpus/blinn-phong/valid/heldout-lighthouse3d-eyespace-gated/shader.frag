#version 300 es
precision highp float;

uniform vec4 diffuse;
uniform vec4 ambient;
uniform vec4 specular;
uniform float shininess;

in vec3 DataOut_normal;
in vec3 DataOut_eye;
in vec3 DataOut_lightDir;

out vec4 colorOut;

void main() {
    // set the specular term to black
    vec4 spec = vec4(0.0);

    // normalize both input vectors
    vec3 n = normalize(DataOut_normal);
    vec3 e = normalize(DataOut_eye);
    vec3 l = normalize(DataOut_lightDir);

    float intensity = max(dot(n, l), 0.0);

    // if the vertex is lit compute the specular color
    if (intensity > 0.0) {
        // compute the half vector
        vec3 h = normalize(l + e);
        // compute the specular term into spec
        float intSpec = max(dot(h, n), 0.0);
        spec = specular * pow(intSpec, shininess);
    }
    colorOut = vec4((intensity * diffuse + spec + ambient).rgb, 1.0);
}
