#version 300 es
precision highp float;
uniform vec3 uLightColor;
uniform vec3 uColor;
uniform float uAmbient;
uniform float uDiffuse;
uniform float uSpecular;
uniform float uShininess;
in vec3 vViewPosition;
in vec3 vNormal;
in vec3 vLightView;
out vec4 pc_fragColor;
void main() {
    vec3 normal = normalize(vNormal);
    vec3 viewDir = normalize(vViewPosition);           // fragment -> eye in view space
    vec3 lightDir = normalize(vLightView + vViewPosition);
    vec3 halfDir = normalize(lightDir + viewDir);
    float dotNL = clamp(dot(normal, lightDir), 0.0, 1.0);
    float dotNH = clamp(dot(normal, halfDir), 0.0, 1.0);
    vec3 outgoing = (uAmbient + uDiffuse * dotNL) * uColor * uLightColor
                  + uSpecular * pow(dotNH, uShininess) * uLightColor;
    pc_fragColor = vec4(outgoing, 1.0);
}
