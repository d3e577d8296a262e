#version 300 es
// Slice-mask fragment: every texel of the quad is a slice the light's depth range covers.
precision highp float;
flat in vec4 vValue;
out vec4 clMask;
void main() { clMask = vValue; }
