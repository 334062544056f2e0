#version 100
#ifdef GL_FRAGMENT_PRECISION_HIGH
precision highp float;
#else
precision mediump float;
#endif

varying vec3 vPosW;
varying vec3 vNormW;

uniform vec3 lightPosition;
uniform vec3 objectColor;

void main(void) {
    vec3 N = normalize(vNormW);
    vec3 L = normalize(lightPosition - vPosW);
    float Id = clamp(dot(N, L), 0.0, 1.0);
    gl_FragColor = vec4(objectColor * Id, 1.0);
}
