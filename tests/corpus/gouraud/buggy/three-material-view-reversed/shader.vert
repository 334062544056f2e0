// three.js ShaderMaterial: the prelude declares the built-ins.
uniform vec3 uLightPosition;
uniform vec3 uLightDirection;
uniform bool uDirectional;
uniform vec3 uColor;
uniform vec3 uLightColor;
uniform float uKa;
uniform float uKd;
uniform float uKs;
uniform float uShininess;

varying vec3 vColor;

void main() {
    vec4 worldPos = modelMatrix * vec4(position, 1.0);
    vec3 p = worldPos.xyz;
    vec3 n = normalize(transpose(inverse(mat3(modelMatrix))) * normal);
    vec3 l = uDirectional ? normalize(uLightDirection)
                          : normalize(uLightPosition - p);
    vec3 v = normalize(p - cameraPosition);
    float diffuse = uKd * clamp(dot(n, l), 0.0, 1.0);
    vec3 r = reflect(-l, n);
    float specular = uKs * pow(clamp(dot(r, v), 0.0, 1.0), uShininess);
    vColor = (uKa + diffuse) * uColor * uLightColor + specular * uLightColor;
    gl_Position = projectionMatrix * viewMatrix * worldPos;
}
