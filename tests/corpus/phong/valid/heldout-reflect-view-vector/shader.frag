#version 300 es
precision highp float;
in vec3 worldPos;
in vec3 worldNormal;
uniform vec4 lightPosition;   // vec4 form, w = 1
uniform vec3 cameraPosition;
uniform vec3 lightColor;
uniform vec3 objectColor;
uniform float ka, kd, ks, shininess;
out vec4 fragColor;
void main() {
    vec3 N = normalize(worldNormal);
    vec3 L = normalize(lightPosition.xyz - worldPos);
    vec3 V = normalize(cameraPosition - worldPos);
    // <r, v> == <reflect(-v, n), l>: reflect the view vector instead of the light
    vec3 Rv = reflect(-V, N);
    float NdotL = dot(N, L);
    float diffuse = max(NdotL, 0.0);
    float specular = pow(max(dot(Rv, L), 0.0), shininess);
    fragColor = vec4((ka + kd * diffuse) * objectColor * lightColor + ks * specular * lightColor, 1.0);
}
