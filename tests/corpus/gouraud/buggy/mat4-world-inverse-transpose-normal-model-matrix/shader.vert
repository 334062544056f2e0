#version 300 es
// WebGL2 Fundamentals' u_worldInverseTranspose, applied to vec4(normal, 0).
in vec3 vertexPosition;
in vec3 vertexNormal;
uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;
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

out vec3 vColor;

void main() {
    vec4 worldPos = mMatrix * vec4(vertexPosition, 1.0);
    vec3 p = worldPos.xyz;
    vec3 n = normalize(mat3(mMatrix) * vertexNormal);
    vec3 l = directionalLight ? normalize(lightDirection)
                              : normalize(lightPosition - p);
    vec3 v = normalize(cameraPosition - p);
    float diffuse = kd * clamp(dot(n, l), 0.0, 1.0);
    vec3 r = reflect(-l, n);
    float specular = ks * pow(clamp(dot(r, v), 0.0, 1.0), shininess);
    vColor = (ka + diffuse) * objectColor * lightColor + specular * lightColor;
    gl_Position = pMatrix * vMatrix * worldPos;
}
