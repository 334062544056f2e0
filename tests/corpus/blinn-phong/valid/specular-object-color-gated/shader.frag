#version 300 es
// Valid alternative: specular also tinted by the object colour (objectColor * lightColor),
// highlight only where the surface faces the light; point light only.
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

void main() {
    vec3 n = normalize(fragmentNormalWorld);
    vec3 l = normalize(lightPosition - fragmentPositionWorld);
    vec3 v = normalize(cameraPosition - fragmentPositionWorld);
    float nl = dot(n, l);
    float I_s = 0.0;
    if (nl > 0.0) {
        vec3 h = normalize(l + v);
        I_s = ks * pow(max(dot(n, h), 0.0), shininess);
    }
    vec3 c = objectColor * lightColor;
    fragColor = vec4((ka + kd * max(nl, 0.0) + I_s) * c, 1.0);
}
