#version 300 es
precision highp float;
in vec3 vObjPosition;
in vec3 vObjNormal;
uniform mat4 mMatrix;
uniform mat3 uNormalMatrix;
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
    // both transforms are linear/affine, so doing them after interpolation is exact
    vec3 p = (mMatrix * vec4(vObjPosition, 1.0)).xyz;
    vec3 n = normalize(uNormalMatrix * vObjNormal);
    vec3 l = directionalLight ? normalize(lightDirection) : normalize(lightPosition - p);
    vec3 v = normalize(cameraPosition - p);
    vec3 r = reflect(-l, n);
    float Id = kd * clamp(dot(n, l), 0.0, 1.0);
    float Is = ks * pow(clamp(dot(r, v), 0.0, 1.0), shininess);
    fragColor = vec4((ka + Id) * objectColor * lightColor + Is * lightColor, 1.0);
}
