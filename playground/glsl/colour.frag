#version 300 es
precision mediump float;
in vec3 vColour;
uniform float uAlpha;
out vec4 outColor;
void main() { outColor = vec4(vColour, uAlpha); }
