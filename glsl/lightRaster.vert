#version 300 es
// Pass lightRaster: one quad (two triangles, six vertices) per light into a mask atlas, all
// lights in one non-instanced draw: SwiftShader runs each instance of an instanced draw
// separately (measured ~26 us per instance, 220 ms for 4,096 lights), a plain draw in one go.
// CL_SLICE_MASK selects the
// slice-mask variant (quad over the light's slice range) over the tile-mask one (its tile rect).
// One convex quad per light and mask word: every (light, texel) pair is written at most once,
// which is what makes ONE/ONE blending an exact bitwise OR.
#include "common"
#include "grid"
#include "boundsRecord"

uniform ivec4 clRasterLayout; // blocks per row, block width, block height, 0
uniform vec2 clTarget;        // atlas size in texels

flat out vec4 vSphere;
flat out vec4 vValue;
flat out ivec2 vBlock;

void main() {
  int i = gl_VertexID / 6;
  vec4 sph = clBoundsTexel(i, 0);
  vSphere = sph;
  vValue = vec4(0.0);
  vBlock = ivec2(0);
  if (sph.w < 0.0) { gl_Position = vec4(-2.0, -2.0, 0.0, 1.0); return; } // zero-area, clipped
  int word = i / (4 * CL_BITS);
  int bit = i - word * 4 * CL_BITS;
  int chan = bit / CL_BITS;
  bit -= chan * CL_BITS;
  ivec2 block = ivec2(word % clRasterLayout.x, word / clRasterLayout.x) * clRasterLayout.yz;
#if CL_SLICE_MASK
  vec4 sl = clBoundsTexel(i, 2);
  vec2 lo = vec2(block) + vec2(sl.x, 0.0);
  vec2 hi = vec2(block) + vec2(sl.y + 1.0, 1.0);
#else
  vec4 rc = clBoundsTexel(i, 1);
  vec2 lo = vec2(block) + rc.xy;
  vec2 hi = vec2(block) + rc.zw + 1.0;
#endif
  int q = gl_VertexID - 6 * i; // corners of triangles (0,1,2) and (2,1,3) of the quad
  int k = q < 3 ? q : (q == 3 ? 2 : (q == 4 ? 1 : 3));
  vec2 corner = vec2(float(k & 1), float(k >> 1));
  gl_Position = vec4(mix(lo, hi, corner) / clTarget * 2.0 - 1.0, 0.0, 1.0);
  float v = float(1u << uint(bit)); // exact: bit < 24
#if !CL_MASK_FLOAT
  v /= 255.0; // unorm8 conversion rounds k/255 back to exactly k
#endif
  vValue = vec4(equal(ivec4(chan), ivec4(0, 1, 2, 3))) * v;
  vBlock = block;
}
