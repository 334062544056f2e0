#version 300 es
precision highp float;
in vec3 vObjPos;
in vec3 vWorldPos;
uniform mat3 uNormalMatrix;
uniform mat4 mMatrix;
uniform vec3 cameraPosition;
uniform vec3 lightPosition;
uniform vec3 lightDirection;
uniform bool directionalLight;
uniform vec3 lightColor;
uniform vec3 objectColor;
uniform float ka, kd, ks, shininess;
out vec4 fragColor;
void main() {
    // object-space face normal, brought to world space like any other normal:
    // (M a) x (M b) = det(M) (M^-1)^T (a x b), so only the sign can differ
    vec3 nObj = cross(dFdx(vObjPos), dFdy(vObjPos));
    vec3 n = normalize(uNormalMatrix * nObj);
    vec3 v = normalize(cameraPosition - vWorldPos);
    n *= sign(determinant(mat3(mMatrix)));   // (Ma)x(Mb) = det(M) M^-T (axb): undo the mirror sign
    vec3 l = directionalLight ? normalize(lightDirection) : normalize(lightPosition - vWorldPos);
    vec3 h = normalize(l + v);
    float diff = max(dot(n, l), 0.0);
    float spec = pow(max(dot(n, h), 0.0), shininess);
    fragColor = vec4((ka + kd * diff) * objectColor * lightColor + ks * spec * lightColor, 1.0);
}
