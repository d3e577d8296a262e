#version 300 es
// Fragment stage of the transform-feedback programs: never runs (RASTERIZER_DISCARD).
precision highp float;
out vec4 clUnused;
void main() { clUnused = vec4(0.0); }
