#version 300 es
// Lit from the camera position itself (checked with --param light.position=camera).
in vec3 vertexPosition;
in vec3 vertexNormal;
uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;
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
    vec3 n = normalize(transpose(inverse(mat3(mMatrix))) * vertexNormal);
    vec3 l = normalize(p - cameraPosition);
    vec3 v = normalize(cameraPosition - p);
    float diffuse = kd * clamp(dot(n, l), 0.0, 1.0);
    vec3 r = reflect(-l, n);
    float specular = ks * pow(clamp(dot(r, v), 0.0, 1.0), shininess);
    vColor = (ka + diffuse) * objectColor * lightColor + specular * lightColor;
    gl_Position = pMatrix * vMatrix * worldPos;
}
