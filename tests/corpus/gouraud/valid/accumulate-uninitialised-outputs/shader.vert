#version 300 es
// Gouraud, per vertex: ambient, diffuse and specular passed as three varyings,
// the two lit terms accumulated into outputs that are never set to zero first
// (issue 24). WebGL starts them at 0, so in a browser this is correct; GLSL
// itself leaves them undefined.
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

out vec3 ambient;
out vec3 diffuse;
out vec3 specular;

void main() {
    vec4 positionWorld = mMatrix * vec4(vertexPosition, 1.0);
    vec3 p = positionWorld.xyz;
    vec3 n = normalize(transpose(inverse(mat3(mMatrix))) * vertexNormal);
    vec3 l = directionalLight ? normalize(lightDirection) : normalize(lightPosition - p);
    vec3 v = normalize(cameraPosition - p);
    vec3 r = reflect(-l, n);

    ambient = ka * objectColor * lightColor;
    diffuse = diffuse + kd * max(dot(n, l), 0.0) * objectColor * lightColor;
    specular = specular + ks * pow(max(dot(r, v), 0.0), shininess) * lightColor;
    gl_Position = pMatrix * vMatrix * positionWorld;
}
