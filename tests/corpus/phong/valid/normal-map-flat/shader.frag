#version 300 es
// Phong with a tangent-space normal map. Checked with the flat map
// (0.5, 0.5, 1): decoded as 2c - 1 it is (0, 0, 1), the surface's own normal,
// exactly, as glint's float constant textures hold 0.5 exactly (in RGBA8 it
// would be 128/255 and tilt every normal by 0.32 degrees).
precision highp float;
in vec3 worldPosition;
in vec3 worldNormal;
in vec2 vUv;
uniform vec3 lightPosition;
uniform vec3 lightDirection;
uniform bool directionalLight;
uniform vec3 objectColor;
uniform vec3 lightColor;
uniform float ka;
uniform float kd;
uniform float ks;
uniform float shininess;
uniform vec3 cameraPosition;
uniform sampler2D normalMap;
out vec4 fragColor;

void main() {
    vec3 N = normalize(worldNormal);
    // Any tangent frame: a flat map's normal does not depend on it.
    vec3 helper = abs(N.y) < 0.9 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
    vec3 T = normalize(cross(helper, N));
    vec3 B = cross(N, T);
    vec3 m = texture(normalMap, vUv).rgb * 2.0 - 1.0;
    vec3 n = normalize(mat3(T, B, N) * m);
    vec3 p = worldPosition;
    vec3 l = directionalLight ? normalize(lightDirection) : normalize(lightPosition - p);
    vec3 v = normalize(cameraPosition - p);
    float diffuse = kd * clamp(dot(n, l), 0.0, 1.0);
    vec3 r = reflect(-l, n);
    float specular = ks * pow(clamp(dot(r, v), 0.0, 1.0), shininess);
    fragColor = vec4((ka + diffuse) * objectColor * lightColor + specular * lightColor, 1.0);
}
