#version 300 es
precision highp float;
flat in vec4 vValue;
out vec4 clMask;
void main() { clMask = vValue; }
