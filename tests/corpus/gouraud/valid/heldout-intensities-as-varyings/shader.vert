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
uniform float kd;
uniform float ks;
uniform float shininess;

out vec2 intensities;   // x = I_d, y = I_s

void main() {
    vec3 p = (mMatrix * vec4(vertexPosition, 1.0)).xyz;
    mat3 normalMatrix = transpose(inverse(mat3(mMatrix)));
    vec3 n = normalize(normalMatrix * vertexNormal);
    vec3 l;
    if (directionalLight) {
        l = normalize(lightDirection);
    } else {
        l = normalize(lightPosition - p);
    }
    vec3 v = normalize(cameraPosition - p);
    float nl = dot(n, l);
    vec3 r = normalize(2.0 * nl * n - l);     // handout: r = (2<n,l>n - l)/||.||
    float Id = kd * clamp(nl, 0.0, 1.0);
    float Is = ks * pow(clamp(dot(r, v), 0.0, 1.0), shininess);
    intensities = vec2(Id, Is);
    gl_Position = pMatrix * vMatrix * vec4(p, 1.0);
}
