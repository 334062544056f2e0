#version 330 core
// Valid alternative: desktop GLSL 3.30, max() instead of clamp() (a dot of unit
// vectors never exceeds 1), camera position from inverse(vMatrix) as the handout suggests.
in vec3 fragmentPositionWorld;
in vec3 fragmentNormalWorld;

uniform mat4 vMatrix;
uniform vec3 lightPosition;
uniform vec3 lightDirection;
uniform bool directionalLight;
uniform vec3 lightColor;
uniform vec3 objectColor;
uniform float ka;
uniform float kd;
uniform float ks;
uniform float shininess;

out vec4 fragColor;

void main() {
    vec3 cameraWorld = (inverse(vMatrix) * vec4(0.0, 0.0, 0.0, 1.0)).xyz;
    vec3 p = fragmentPositionWorld;
    vec3 n = normalize(fragmentNormalWorld);
    vec3 l = normalize(directionalLight ? lightDirection : lightPosition - p);
    vec3 v = normalize(cameraWorld - p);
    vec3 h = normalize(l + v);
    float I_d = kd * max(dot(n, l), 0.0);
    float I_s = ks * pow(max(dot(n, h), 0.0), shininess);
    fragColor = vec4((ka + I_d) * objectColor * lightColor + I_s * lightColor, 1.0);
}
