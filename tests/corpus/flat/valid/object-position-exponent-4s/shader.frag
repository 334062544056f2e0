#version 300 es
// Exponent 4s (the handout's s' = 4s hint) and the camera position from
// inverse(vMatrix); point light only.
precision highp float;
in vec3 objectPosition;
uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform vec3 lightPosition;
uniform vec3 lightColor;
uniform vec3 objectColor;
uniform float ka;
uniform float kd;
uniform float ks;
uniform float shininess;
out vec4 fragColor;
void main() {
    vec3 p = (mMatrix * vec4(objectPosition, 1.0)).xyz;
    vec3 camera = (inverse(vMatrix) * vec4(0.0, 0.0, 0.0, 1.0)).xyz;
    vec3 n = normalize(cross(dFdx(p), dFdy(p)));
    vec3 l = normalize(lightPosition - p);
    vec3 v = normalize(camera - p);
    vec3 h = normalize(l + v);
    float I_d = kd * clamp(dot(n, l), 0.0, 1.0);
    float I_s = ks * pow(clamp(dot(n, h), 0.0, 1.0), 4.0 * shininess);
    fragColor = vec4((ka + I_d) * objectColor * lightColor + I_s * lightColor, 1.0);
}
