#version 330 core
// Valid alternative: desktop GLSL 3.30; the face normal as the negated
// cross(dFdy, dFdx) (the same vector as cross(dFdx, dFdy)); max() instead of clamp().
in vec3 fragmentPositionWorld;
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
out vec4 fragColor;
void main() {
    vec3 p = fragmentPositionWorld;
    vec3 n = -normalize(cross(dFdy(p), dFdx(p)));
    vec3 l = normalize(directionalLight ? lightDirection : lightPosition - p);
    vec3 v = normalize(cameraPosition - p);
    vec3 h = normalize(l + v);
    float I_d = kd * max(dot(n, l), 0.0);
    float I_s = ks * pow(max(dot(n, h), 0.0), shininess);
    fragColor = vec4((ka + I_d) * objectColor * lightColor + I_s * lightColor, 1.0);
}
