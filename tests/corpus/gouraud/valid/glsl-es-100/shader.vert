#version 100
// Valid alternative: WebGL 1 style GLSL ES 1.00 (attribute/varying,
// gl_FragColor). It has no inverse(), so the normal matrix comes from
// ShaderLabWeb's "Normal Matrix" attachment. Point and directional light.
attribute vec3 vertexPosition;
attribute vec3 vertexNormal;
uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;
uniform mat3 normalMatrix;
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
varying vec3 vColor;
void main() {
    vec4 world = mMatrix * vec4(vertexPosition, 1.0);
    vec3 n = normalize(normalMatrix * vertexNormal);
    vec3 l;
    if (directionalLight) {
        l = normalize(lightDirection);
    } else {
        l = normalize(lightPosition - world.xyz);
    }
    vec3 v = normalize(cameraPosition - world.xyz);
    float nl = dot(n, l);
    vec3 r = normalize(2.0 * nl * n - l);
    float diffuse = kd * clamp(nl, 0.0, 1.0);
    float specular = ks * pow(clamp(dot(r, v), 0.0, 1.0), shininess);
    vColor = (ka + diffuse) * objectColor * lightColor + specular * lightColor;
    gl_Position = pMatrix * vMatrix * world;
}
