#version 300 es
precision highp float;

in vec3 Pw;
in vec3 Nw;

uniform mat4 invView;
uniform vec4 lightPos;
uniform vec4 lightDir;
uniform bool isDirectional;
uniform vec4 lightCol;
uniform vec4 albedo;
uniform float ka;
uniform float kd;
uniform float ks;
uniform float shininess;

out vec4 fragColor;

void main() {
    vec3 camPos = (invView * vec4(0.0, 0.0, 0.0, 1.0)).xyz;
    vec3 N = normalize(Nw);
    vec3 L;
    if (isDirectional) {
        L = lightDir.xyz;                 // a direction, already a unit vector
    } else {
        L = normalize(lightPos.xyz - Pw);
    }
    vec3 V = normalize(camPos - Pw);
    vec3 H = normalize(L + V);
    float NdotL = clamp(dot(N, L), 0.0, 1.0);
    float NdotH = clamp(dot(N, H), 0.0, 1.0);
    vec3 c = (ka + kd * NdotL) * albedo.rgb * lightCol.rgb + ks * pow(NdotH, shininess) * lightCol.rgb;
    fragColor = vec4(c, 1.0);
}
