#version 300 es
precision highp float;
in vec3 vNormalObj;
in vec3 vToLightObj;
uniform mat4 mMatrix;
uniform vec3 objectColor;
out vec4 fragColor;
void main() {
    // <(M^-1)^T n, M l> = <n, l>: the unnormalised dot product is the same in object space;
    // only the two lengths must be measured in world space.
    mat3 M = mat3(mMatrix);
    float lenN = length(transpose(inverse(M)) * vNormalObj);
    float lenL = length(M * vToLightObj);
    float cosNL = dot(vNormalObj, vToLightObj) / (lenN * lenL);
    fragColor = vec4(objectColor * clamp(cosNL, 0.0, 1.0), 1.0);
}
