#version 300 es
// Pass lightRaster: one instanced quad per light into a mask atlas. CL_SLICE_MASK selects the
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
  int i = gl_InstanceID;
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
  vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1));
  gl_Position = vec4(mix(lo, hi, corner) / clTarget * 2.0 - 1.0, 0.0, 1.0);
  float v = float(1u << uint(bit)); // exact: bit < 24
#if !CL_MASK_FLOAT
  v /= 255.0; // unorm8 conversion rounds k/255 back to exactly k
#endif
  vValue = vec4(equal(ivec4(chan), ivec4(0, 1, 2, 3))) * v;
  vBlock = block;
}
