#version 300 es
// HOSTILE (issue 22, finding 2): 10^6 terms, one expression tree deep enough to overflow glslang's stack.
precision highp float;
uniform float u;
#define A u+u+u+u+u+u+u+u+u+u
#define B A+A+A+A+A+A+A+A+A+A
#define C B+B+B+B+B+B+B+B+B+B
#define D C+C+C+C+C+C+C+C+C+C
#define E D+D+D+D+D+D+D+D+D+D
#define F E+E+E+E+E+E+E+E+E+E
out vec4 fragColor;
void main() {
    float y = F;
    fragColor = vec4(y);
}
