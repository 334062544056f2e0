#version 300 es
// Valid alternative: max(dot, 0) instead of clamp (dots of unit vectors never
// exceed 1), and the camera position computed from the view matrix as the
// handout suggests, vMatrix^-1 (0,0,0,1), instead of a cameraPosition uniform.
// Point light only.
precision highp float;

in vec3 fragmentPositionWorld;
in vec3 fragmentNormalWorld;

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
    vec3 p = fragmentPositionWorld;
    vec3 camera = (inverse(vMatrix) * vec4(0.0, 0.0, 0.0, 1.0)).xyz;
    vec3 n = normalize(fragmentNormalWorld);
    vec3 l = normalize(lightPosition - p);
    vec3 v = normalize(camera - p);
    vec3 r = normalize(2.0 * dot(n, l) * n - l);
    float I_d = kd * max(dot(n, l), 0.0);
    float I_s = ks * pow(max(dot(r, v), 0.0), shininess);
    fragColor = vec4((ka + I_d) * objectColor * lightColor + I_s * lightColor, 1.0);
}
