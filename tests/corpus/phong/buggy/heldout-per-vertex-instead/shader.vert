#version 300 es
in vec3 vertexPosition;
in vec3 vertexNormal;

uniform mat4 u_model;
uniform mat4 u_view;
uniform mat4 u_projection;
uniform mat3 u_normalMatrix;
uniform vec3 u_eye;
uniform vec3 u_lightPos;
uniform vec3 u_lightColor;
uniform vec3 u_albedo;
uniform float ka;
uniform float kd;
uniform float ks;
uniform float shininess;

out vec3 v_color;

void main() {
    vec3 P = (u_model * vec4(vertexPosition, 1.0)).xyz;
    vec3 N = normalize(u_normalMatrix * vertexNormal);
    vec3 L = normalize(u_lightPos - P);
    vec3 V = normalize(u_eye - P);
    vec3 R = reflect(-L, N);
    float Id = kd * clamp(dot(N, L), 0.0, 1.0);
    float Is = ks * pow(clamp(dot(R, V), 0.0, 1.0), shininess);
    v_color = (ka + Id) * u_albedo * u_lightColor + Is * u_lightColor;
    gl_Position = u_projection * u_view * vec4(P, 1.0);
}
