#version 300 es
precision highp float;

in vec3 fragPos;
in vec3 fragNormal;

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

out vec4 fragColor;

void main()
{
    // face normal from the derivatives (of the wrong varying: the normal)
    vec3 faceNormal = normalize(cross(dFdx(fragNormal), dFdy(fragNormal)));

    vec3 lightDir = directionalLight ? normalize(lightDirection) : normalize(lightPosition - fragPos);
    vec3 viewDir = normalize(cameraPosition - fragPos);
    vec3 halfway = normalize(lightDir + viewDir);

    float diffuse = max(dot(faceNormal, lightDir), 0.0);
    float specular = pow(max(dot(faceNormal, halfway), 0.0), shininess);

    vec3 ambient = ka * objectColor * lightColor;
    fragColor = vec4(ambient + kd * diffuse * objectColor * lightColor + ks * specular * lightColor, 1.0);
}
