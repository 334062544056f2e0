precision mediump float;

varying vec3 v_pos;
varying vec3 v_normal;

uniform vec3 lightPosition;
uniform vec3 objectColor;

void main() {
    vec3 N = normalize(v_normal);
    vec3 L = lightPosition - v_pos;
    float diffuse = clamp(dot(N, L), 0.0, 1.0);
    gl_FragColor = vec4(objectColor * diffuse, 1.0);
}
