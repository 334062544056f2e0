#version 300 es
in vec3 vertexPosition;
in vec3 vertexNormal;

uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;
uniform vec3 lightPosition;
uniform vec3 lightDirection;
uniform bool directionalLight;
uniform vec3 lightColor;
uniform vec3 objectColor;
uniform float ka;
uniform float kd;
uniform float ks;
uniform float shininess;

out vec3 vColor;

void main() {
    vec3 pos = (mMatrix * vec4(vertexPosition, 1.0)).xyz;
    vec3 nrm = normalize(transpose(inverse(mat3(mMatrix))) * vertexNormal);
    // camera position = negated translation of the view matrix
    vec3 eye = -vMatrix[3].xyz;

    vec3 l = directionalLight ? normalize(lightDirection) : normalize(lightPosition - pos);
    vec3 v = normalize(eye - pos);
    vec3 r = reflect(-l, nrm);

    float ambient = ka;
    float diffuse = kd * max(dot(nrm, l), 0.0);
    float specular = ks * pow(max(dot(r, v), 0.0), shininess);
    vColor = (ambient + diffuse) * objectColor * lightColor + specular * lightColor;
    gl_Position = pMatrix * vMatrix * vec4(pos, 1.0);
}
