// How a light's bit reaches a mask texel, shared by the lightRaster pass and the start-up
// self-test that certifies it (passes/maskSelfTest.js draws with this very code):
// one quad per light (two triangles, six vertices, all lights in one non-instanced draw),
// carrying 2^bit in one channel. Every (light, texel) pair is written at most once, which is
// what makes ONE/ONE blending an exact bitwise OR.

// Clip-space position of vertex q (0..5) of the quad [lo, hi) in a target of `size` texels.
// Corners of triangles (0,1,2) and (2,1,3).
vec4 clQuadVertex(int q, vec2 lo, vec2 hi, vec2 size) {
  int k = q < 3 ? q : (q == 3 ? 2 : (q == 4 ? 1 : 3));
  vec2 corner = vec2(float(k & 1), float(k >> 1));
  return vec4(mix(lo, hi, corner) / size * 2.0 - 1.0, 0.0, 1.0);
}

// The value light i adds to its mask texel: 2^bit in channel chan (bit < CL_BITS <= 24 is exact
// in float; RGBA8 stores k/255, which the unorm conversion rounds back to exactly k).
vec4 clMaskValue(int i) {
  int bit = i % (4 * CL_BITS);
  int chan = bit / CL_BITS;
  bit -= chan * CL_BITS;
  float v = float(1u << uint(bit));
#if !CL_MASK_FLOAT
  v /= 255.0;
#endif
  return vec4(equal(ivec4(chan), ivec4(0, 1, 2, 3))) * v;
}
