#version 300 es
// Positions, directions and colours handed in as vec4 uniforms.
in vec3 vertexPosition;
in vec3 vertexNormal;
uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;
uniform vec4 lightPosition;
uniform vec4 lightDirection;
uniform bool directionalLight;
uniform vec4 objectColor;
uniform vec4 lightColor;
uniform float ka;
uniform float kd;
uniform float ks;
uniform float shininess;
uniform vec4 cameraPosition;

out vec3 vColor;

void main() {
    vec4 worldPos = mMatrix * vec4(vertexPosition, 1.0);
    vec3 p = worldPos.xyz;
    vec3 n = normalize(transpose(inverse(mat3(mMatrix))) * vertexNormal);
    vec3 l = directionalLight ? normalize(lightDirection.xyz)
                              : normalize(lightPosition.xyz - p);
    vec3 v = normalize(p - cameraPosition.xyz);
    float diffuse = kd * clamp(dot(n, l), 0.0, 1.0);
    vec3 r = reflect(-l, n);
    float specular = ks * pow(clamp(dot(r, v), 0.0, 1.0), shininess);
    vColor = (ka + diffuse) * objectColor.rgb * lightColor.rgb + specular * lightColor.rgb;
    gl_Position = pMatrix * vMatrix * worldPos;
}
