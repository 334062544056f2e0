void main() {}
#version 300 es /* ab */
#line 0x10 2
#line 010
#line 99999999999
