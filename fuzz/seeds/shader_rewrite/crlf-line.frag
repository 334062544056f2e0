#version 300 es
#line 1
#define P lo\
wp
P float x; /* mediump
*/ out vec4 gl_FragColor_;
