#version 300 es
// The light position as three floats, the colour in 0-255, the light direction pointing away
// from the light and a premultiplied ambient colour.
in vec3 vertexPosition;
in vec3 vertexNormal;
uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;
uniform float lightX;
uniform float lightY;
uniform float lightZ;
uniform vec3 lightDirFromLight; // points from the light into the scene
uniform bool directionalLight;
uniform vec3 objectColor255; // the colour picker's 0-255 values
uniform vec3 lightColor;
uniform vec3 ambientColor; // ka * objectColor * lightColor, premultiplied
uniform float kd;
uniform float ks;
uniform float shininess;
uniform vec3 cameraPosition;

out vec3 vColor;

void main() {
    vec4 worldPos = mMatrix * vec4(vertexPosition, 1.0);
    vec3 p = worldPos.xyz;
    vec3 n = normalize(transpose(inverse(mat3(mMatrix))) * vertexNormal);
    vec3 l = directionalLight ? normalize(lightDirFromLight)
                              : normalize(vec3(lightX, lightY, lightZ) - p);
    vec3 v = normalize(cameraPosition - p);
    float diffuse = kd * clamp(dot(n, l), 0.0, 1.0);
    vec3 r = reflect(-l, n);
    float specular = ks * pow(clamp(dot(r, v), 0.0, 1.0), shininess);
    vColor = ambientColor + diffuse * (objectColor255 / 255.0) * lightColor + specular * lightColor;
    gl_Position = pMatrix * vMatrix * worldPos;
}
