#version 300 es
precision mediump float;
in vec3 fragmentPositionWorld;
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
    vec3 p = fragmentPositionWorld;
    vec3 v = normalize(cameraPosition - p);
    // tangents in the "wrong" order; the sign is fixed so the normal faces the camera
    vec3 n = normalize(cross(dFdy(p), dFdx(p)));
    if (dot(n, v) < 0.0) n = -n;
    vec3 l = normalize(lightPosition - p);
    vec3 h = normalize(l + v);
    float diff = max(dot(n, l), 0.0);
    float spec = pow(max(dot(n, h), 0.0), shininess);
    fragColor = vec4(objectColor * lightColor * (ka + kd * diff) + ks * spec * lightColor, 1.0);
}
