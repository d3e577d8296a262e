#version 300 es
// Difference view: the selected mode (A) against the reference (B). Identical pixels show A in
// dim grey, differing pixels in red, brighter for larger differences (x uGain).
precision highp float;
uniform highp sampler2D uA;
uniform highp sampler2D uB;
uniform float uGain;
out vec4 outColor;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec3 a = texelFetch(uA, p, 0).rgb, b = texelFetch(uB, p, 0).rgb;
  vec3 d = abs(a - b);
  float m = max(d.r, max(d.g, d.b));
  float g = dot(a, vec3(0.3, 0.59, 0.11));
  outColor = m > 0.0 ? vec4(mix(vec3(0.6, 0.0, 0.0), vec3(1.0, 0.3, 0.3), min(1.0, m * uGain)), 1.0) : vec4(vec3(0.12 + 0.35 * g), 1.0);
}
