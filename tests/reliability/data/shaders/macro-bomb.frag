#version 300 es
// HOSTILE (issue 22, finding 2): 374 bytes that expand to 10^8 terms; glslang grows to gigabytes.
precision highp float;
uniform float u;
#define A u+u+u+u+u+u+u+u+u+u
#define B A+A+A+A+A+A+A+A+A+A
#define C B+B+B+B+B+B+B+B+B+B
#define D C+C+C+C+C+C+C+C+C+C
#define E D+D+D+D+D+D+D+D+D+D
#define F E+E+E+E+E+E+E+E+E+E
#define G F+F+F+F+F+F+F+F+F+F
#define H G+G+G+G+G+G+G+G+G+G
out vec4 fragColor;
void main() {
    float y = H;
    fragColor = vec4(y);
}
