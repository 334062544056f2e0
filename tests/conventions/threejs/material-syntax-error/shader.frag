// three.js ShaderMaterial with an undeclared identifier on line 8: the prelude
// three.js puts before it must not shift the line the message names.
varying vec3 vWorldPosition;
varying vec3 vNormal;
uniform vec3 uColor;

void main() {
    vec3 n = normalize(vNormall);
    gl_FragColor = vec4(uColor * n.z, 1.0);
}
