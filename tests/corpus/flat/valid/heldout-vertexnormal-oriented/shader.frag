#version 300 es
precision highp float;
in vec3 vPos;
in vec3 vSmoothNormal;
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
    vec3 faceN = normalize(cross(dFdy(vPos), dFdx(vPos)));
    // orient the face normal like the mesh's own (outward) vertex normals
    if (dot(faceN, vSmoothNormal) < 0.0) faceN = -faceN;
    vec3 l = directionalLight ? normalize(lightDirection) : normalize(lightPosition - vPos);
    vec3 v = normalize(cameraPosition - vPos);
    vec3 h = normalize(l + v);
    float diff = clamp(dot(faceN, l), 0.0, 1.0);
    float spec = pow(clamp(dot(faceN, h), 0.0, 1.0), shininess);
    fragColor = vec4((ka + kd * diff) * objectColor * lightColor + ks * spec * lightColor, 1.0);
}
