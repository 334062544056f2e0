#version 300 es
precision highp float;
in vec3 vP;
in vec3 vN;
uniform vec3 lightPosition;
uniform vec3 cameraPosition;
uniform vec3 lightColor;
uniform vec3 objectColor;
uniform float ka, kd, ks, shininess;
out vec4 fragColor;
float relu(float x) { return 0.5 * (x + abs(x)); }   // == max(x, 0)
void main() {
    vec3 n = vN * inversesqrt(dot(vN, vN));
    vec3 toL = lightPosition - vP;
    vec3 l = toL * inversesqrt(dot(toL, toL));
    vec3 toV = cameraPosition - vP;
    vec3 v = toV * inversesqrt(dot(toV, toV));
    float nl = dot(n, l);
    vec3 r = 2.0 * nl * n - l;
    r *= inversesqrt(dot(r, r));
    float Id = kd * min(relu(nl), 1.0);
    float Is = ks * pow(min(relu(dot(r, v)), 1.0), shininess);
    fragColor = vec4(objectColor * lightColor * (ka + Id) + lightColor * Is, 1.0);
}
