#version 300 es
// Gouraud shading as the OpenGL fixed-function pipeline did it: the lit vertex
// colour is clamped to [0,1] before it is interpolated.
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
out vec4 vColor;
void main() {
    vec3 p = vec3(mMatrix * vec4(vertexPosition, 1.0));
    vec3 n = normalize(transpose(inverse(mat3(mMatrix))) * vertexNormal);
    vec3 l = directionalLight ? normalize(lightDirection) : normalize(lightPosition - p);
    vec3 v = normalize(cameraPosition - p);
    vec3 r = reflect(-l, n);
    float Id = kd * clamp(dot(n, l), 0.0, 1.0);
    float Is = ks * pow(clamp(dot(r, v), 0.0, 1.0), shininess);
    vec3 c = (ka + Id) * objectColor * lightColor + Is * lightColor;
    vColor = vec4(clamp(c, 0.0, 1.0), 1.0);      // a colour is in [0,1]
    gl_Position = pMatrix * vMatrix * vec4(p, 1.0);
}
