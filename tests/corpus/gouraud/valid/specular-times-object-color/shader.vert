#version 300 es
// Valid alternative (an accepted variant): the specular term is multiplied by
// the surface colour objectColor * lightColor too, not by the light colour
// only. Written with helper functions. Point and directional light.
in vec3 vertexPosition;
in vec3 vertexNormal;

uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;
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

out vec3 vertexColor;

vec3 toLight(vec3 p) {
    return directionalLight ? normalize(lightDirection) : normalize(lightPosition - p);
}

vec3 phong(vec3 p, vec3 n) {
    vec3 l = toLight(p);
    vec3 v = normalize(cameraPosition - p);
    vec3 r = normalize(2.0 * dot(n, l) * n - l);
    float I = ka + kd * clamp(dot(n, l), 0.0, 1.0) + ks * pow(clamp(dot(r, v), 0.0, 1.0), shininess);
    return I * objectColor * lightColor;
}

void main() {
    vec4 world = mMatrix * vec4(vertexPosition, 1.0);
    mat3 normalMatrix = transpose(inverse(mat3(mMatrix)));
    vertexColor = phong(world.xyz, normalize(normalMatrix * vertexNormal));
    gl_Position = pMatrix * vMatrix * world;
}
