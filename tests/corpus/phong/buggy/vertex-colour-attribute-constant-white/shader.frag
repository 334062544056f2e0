#version 300 es
// Task 3 (Phong), fragment stage: the Phong model per fragment with the
// interpolated, renormalised normal. I_s = ks <r,v>^s, every dot clamped.
// Point light (lightPosition) or directional light (lightDirection, towards the
// light); directionalLight says which.
precision highp float;

in vec3 fragmentPositionWorld;
in vec3 fragmentNormalWorld;
in vec3 vColor;

uniform vec3 cameraPosition;
uniform vec3 lightPosition;
uniform vec3 lightDirection;
uniform bool directionalLight;
uniform vec3 lightColor;
uniform float ka;
uniform float kd;
uniform float ks;
uniform float shininess;

out vec4 fragColor;

void main() {
    vec3 p = fragmentPositionWorld;
    vec3 n = normalize(fragmentNormalWorld);
    vec3 l = directionalLight ? normalize(lightDirection) : normalize(lightPosition - p);
    vec3 v = normalize(cameraPosition - p);
    vec3 r = normalize(2.0 * dot(n, l) * n - l);

    float I_a = ka;
    float I_d = kd * clamp(dot(n, l), 0.0, 1.0);
    float I_s = ks * pow(clamp(dot(r, v), 0.0, 1.0), shininess);
    // BUG: the object colour is the vertex colour, which --bind aColor=1,1,1 makes white
    fragColor = vec4(lightColor * ((I_a + I_d) * vColor + vec3(I_s)), 1.0);
}
