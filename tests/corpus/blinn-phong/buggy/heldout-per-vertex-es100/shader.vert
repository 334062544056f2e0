attribute vec3 vertexPosition;
attribute vec3 vertexNormal;

uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;
uniform mat3 normalMat;
uniform vec3 cameraPosition;
uniform vec3 lightPosition;
uniform vec3 lightColor;
uniform vec3 objectColor;
uniform float ka;
uniform float kd;
uniform float ks;
uniform float shininess;

varying vec3 vColor;

void main() {
    vec4 wp = mMatrix * vec4(vertexPosition, 1.0);
    vec3 n = normalize(normalMat * vertexNormal);
    vec3 l = normalize(lightPosition - wp.xyz);
    vec3 v = normalize(cameraPosition - wp.xyz);
    vec3 h = normalize(l + v);
    float diff = max(dot(n, l), 0.0);
    float spec = pow(max(dot(n, h), 0.0), shininess);
    vColor = (ka + kd * diff) * objectColor * lightColor + ks * spec * lightColor;
    gl_Position = pMatrix * vMatrix * wp;
}
