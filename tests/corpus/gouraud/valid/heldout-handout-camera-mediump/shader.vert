#version 300 es
precision mediump float;
in vec3 vertexPosition;
in vec3 vertexNormal;
uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;
uniform vec3 lightPosition;
uniform vec3 lightColor;
uniform vec3 objectColor;
uniform float ka;
uniform float kd;
uniform float ks;
uniform float shininess;
out vec3 color;
void main() {
    vec4 pw = mMatrix * vec4(vertexPosition, 1.0);
    vec3 cameraPosition = (inverse(vMatrix) * vec4(0.0, 0.0, 0.0, 1.0)).xyz;   // handout hint
    vec3 N = normalize(mat3(transpose(inverse(mMatrix))) * vertexNormal);
    vec3 L = normalize(lightPosition - pw.xyz);
    vec3 V = normalize(cameraPosition - pw.xyz);
    vec3 R = reflect(-L, N);
    float diffuse = clamp(dot(N, L), 0.0, 1.0);
    float specular = clamp(dot(R, V), 0.0, 1.0);
    specular = pow(specular, shininess);
    color = ka * objectColor * lightColor + kd * diffuse * objectColor * lightColor + ks * specular * lightColor;
    gl_Position = pMatrix * vMatrix * pw;
}
