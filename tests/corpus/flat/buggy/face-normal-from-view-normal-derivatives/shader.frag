#version 300 es
precision highp float;

in vec3 eyePos;
in vec3 eyeNormal;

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

out vec4 outColor;

void main() {
    vec3 dx = dFdx(eyeNormal);  // BUG: should be dFdx(eyePos)
    vec3 dy = dFdy(eyeNormal);
    vec3 N = normalize(cross(dx, dy));
    vec3 L = directionalLight ? normalize(mat3(vMatrix) * lightDirection)
                              : normalize((vMatrix * vec4(lightPosition, 1.0)).xyz - eyePos);
    vec3 V = normalize(-eyePos);
    vec3 H = normalize(L + V);
    float diff = kd * clamp(dot(N, L), 0.0, 1.0);
    float spec = ks * pow(clamp(dot(N, H), 0.0, 1.0), shininess);
    outColor = vec4((ka + diff) * objectColor * lightColor + spec * lightColor, 1.0);
}
