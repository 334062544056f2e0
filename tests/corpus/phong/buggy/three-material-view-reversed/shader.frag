precision highp float;

varying vec3 vWorldPosition;
varying vec3 vNormal;
uniform vec3 uLightPosition;
uniform vec3 uLightDirection;
uniform bool uDirectional;
uniform vec3 uColor;
uniform vec3 uLightColor;
uniform float uKa;
uniform float uKd;
uniform float uKs;
uniform float uShininess;

void main() {
    vec3 n = normalize(vNormal);
    vec3 p = vWorldPosition;
    vec3 color;
    vec3 l = uDirectional ? normalize(uLightDirection)
                          : normalize(uLightPosition - p);
    vec3 v = normalize(p - cameraPosition);
    float diffuse = uKd * clamp(dot(n, l), 0.0, 1.0);
    vec3 r = reflect(-l, n);
    float specular = uKs * pow(clamp(dot(r, v), 0.0, 1.0), uShininess);
    color = (uKa + diffuse) * uColor * uLightColor + specular * uLightColor;
    gl_FragColor = vec4(color, 1.0);
}
