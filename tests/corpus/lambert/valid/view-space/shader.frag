#version 300 es
precision highp float;
in vec3 positionView;
in vec3 normalView;
uniform mat4 vMatrix;
uniform vec3 lightPosition;
uniform vec3 lightDirection;
uniform bool directionalLight;
uniform vec3 objectColor;
out vec4 outColor;
void main() {
    vec3 l = directionalLight ? normalize(mat3(vMatrix) * lightDirection)
                              : normalize((vMatrix * vec4(lightPosition, 1.0)).xyz - positionView);
    outColor = vec4(objectColor * clamp(dot(normalize(normalView), l), 0.0, 1.0), 1.0);
}
