attribute vec3 vertexPosition;
attribute vec3 vertexNormal;

uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;
uniform mat3 nMatrix;
uniform vec3 cameraPosition;
uniform vec3 lightPosition;
uniform vec3 lightColor;
uniform vec3 objectColor;
uniform float ka;
uniform float kd;
uniform float ks;
uniform float shininess;

varying vec3 color;

void main() {
    vec3 worldPos = vec3(mMatrix * vec4(vertexPosition, 1.0));
    vec3 N = nMatrix * vertexNormal;      // mesh normals are already unit length
    vec3 L = normalize(lightPosition - worldPos);
    vec3 V = normalize(cameraPosition - worldPos);
    vec3 R = reflect(-L, N);

    float diff = clamp(dot(N, L), 0.0, 1.0);
    float spec = pow(clamp(dot(R, V), 0.0, 1.0), shininess);
    color = (ka + kd * diff) * objectColor * lightColor + ks * spec * lightColor;
    gl_Position = pMatrix * vMatrix * vec4(worldPos, 1.0);
}
