precision highp float;

varying vec3 vWorldPosition;
varying vec3 vNormal;
uniform vec3 uLightPosition;
uniform vec3 uLightDirection;
uniform bool uDirectional;
uniform vec3 uColor;

void main() {
    vec3 n = normalize(vNormal);
    vec3 p = vWorldPosition;
    vec3 color;
    vec3 l = uDirectional ? normalize(uLightDirection)
                          : normalize(uLightPosition - p);
    float diffuse = clamp(dot(n, l), 0.0, 1.0);
    color = uColor * diffuse;
    gl_FragColor = vec4(color, 1.0);
}
