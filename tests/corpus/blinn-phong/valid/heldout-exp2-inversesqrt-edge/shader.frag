#version 300 es
precision highp float;
in vec3 fragmentPositionWorld;
in vec3 fragmentNormalWorld;
uniform vec3 cameraPosition;
uniform vec3 lightPosition;
uniform vec3 lightColor;
uniform vec3 objectColor;
uniform float ka;
uniform float kd;
uniform float ks;
uniform float shininess;
out vec4 fragColor;
#define SATURATE(x) clamp((x), 0.0, 1.0)
void main() {
    vec3 n = fragmentNormalWorld * inversesqrt(dot(fragmentNormalWorld, fragmentNormalWorld));
    vec3 L = lightPosition - fragmentPositionWorld;
    vec3 V = cameraPosition - fragmentPositionWorld;
    vec3 l = L * inversesqrt(dot(L, L));
    vec3 v = V * inversesqrt(dot(V, V));
    vec3 hv = l + v;
    vec3 h = hv * inversesqrt(dot(hv, hv));
    float nh = SATURATE(dot(n, h));
    // pow(nh, s) as exp2(s*log2(nh)); nh == 0 gives exp2(-inf) = 0
    float Is = ks * exp2(shininess * log2(nh));
    float Id = kd * SATURATE(dot(n, l));
    fragColor = vec4(mix(vec3(0.0), objectColor * lightColor, ka + Id) + Is * lightColor, 1.0);
}
