#version 300 es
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

out vec3 vColor;

vec3 phong(vec3 p, vec3 n) {
    vec3 l = directionalLight ? normalize(lightDirection) : normalize(lightPosition - p);
    vec3 v = normalize(p - cameraPosition);          // view direction
    vec3 r = normalize(2.0 * dot(n, l) * n - l);
    float diffuse = kd * clamp(dot(n, l), 0.0, 1.0);
    float specular = ks * pow(clamp(dot(r, v), 0.0, 1.0), shininess);
    return (ka + diffuse) * objectColor * lightColor + specular * lightColor;
}

void main() {
    vec4 wp = mMatrix * vec4(vertexPosition, 1.0);
    vec3 wn = normalize(transpose(inverse(mat3(mMatrix))) * vertexNormal);
    vColor = phong(wp.xyz, wn);
    gl_Position = pMatrix * vMatrix * wp;
}
