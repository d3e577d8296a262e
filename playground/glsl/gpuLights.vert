#version 300 es
// GPU light motion: one vertex per light, rasterizer discard; the three outputs are captured
// interleaved, 12 floats per light: exactly the light store layout (README "GPU lights").
precision highp float;
in vec4 aPosRange;   // texel 0 at t = 0: position, range
in vec4 aColour;     // texel 1: colour * intensity, cosOuter (-2: point light)
in vec4 aDirInner;   // texel 2: unit direction, cosInner
in vec4 aMotion;     // phase, orbit radius, angular speed, vertical amplitude
uniform float uTime;
out vec4 o0;
out vec4 o1;
out vec4 o2;
//MOTION
void main() {
  vec3 p, d;
  moveLight(aPosRange, aColour, aDirInner, aMotion, uTime, p, d);
  o0 = vec4(p, aPosRange.w);
  o1 = aColour;
  o2 = vec4(d, aDirInner.w);
  gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
}
