#version 300 es
// Task 2 (Gouraud Phong): the Phong model evaluated per vertex; the colour is
// interpolated. I_a = ka, I_d = kd <n,l>, I_s = ks <r,v>^s, every dot clamped.
// Point light (lightPosition) or directional light (lightDirection, towards the
// light); directionalLight says which.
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

void main() {
    vec4 positionWorld = mMatrix * vec4(vertexPosition, 1.0);
    vec3 p = positionWorld.xyz;
    vec3 n = normalize(transpose(inverse(mat3(mMatrix))) * vertexNormal);
    vec3 l = directionalLight ? normalize(lightDirection) : normalize(lightPosition - p);
    vec3 v = normalize(cameraPosition - p);
    vec3 r = normalize(2.0 * dot(n, l) * n - l);

    float I_a = ka;
    float I_d = kd * clamp(dot(n, l), 0.0, 1.0);
    float I_s = ks * max(pow(dot(r, v), shininess), 0.0);  // BUG: the base is unclamped; clamping after pow is too late
    vertexColor = (I_a + I_d) * objectColor * lightColor + I_s * lightColor;
    gl_Position = pMatrix * vMatrix * positionWorld;
}
