#version 300 es
// Pass lightRaster: one quad per light into a mask atlas (maskQuad.glsl), all lights in one
// non-instanced draw: SwiftShader runs each instance of an instanced draw separately (measured
// ~26 us per instance, 220 ms for 4,096 lights), a plain draw in one go.
//   tile mask (CL_SLICE_MASK 0): one quad over the light's tile rectangle, six vertices a light;
//   slice mask (CL_SLICE_MASK 1): one quad over its fine-slice range [f0, f1] (level 0 of the
//   word's block, masks.glsl; the sliceLevels pass derives the coarser levels from it).
#include "common"
#include "grid"
#include "boundsRecord"
#include "masks"
#include "maskQuad"

uniform ivec4 clRasterLayout; // blocks per row, block width, block height, 0
uniform vec2 clTarget;        // atlas size in texels

flat out vec4 vSphere;
flat out vec4 vValue;
flat out ivec2 vBlock;

void main() {
  int i = gl_VertexID / 6;
  vec4 sph = clBoundsTexel(i, CL_BOUNDS_SPHERE);
  vSphere = sph;
  vValue = vec4(0.0);
  vBlock = ivec2(0);
  if (sph.w < 0.0) { gl_Position = vec4(-2.0, -2.0, 0.0, 1.0); return; } // zero-area, clipped
  int word = i / CL_BITS_PER_TEXEL;
  ivec2 block = ivec2(word % clRasterLayout.x, word / clRasterLayout.x) * clRasterLayout.yz;
#if CL_SLICE_MASK
  vec4 sl = clBoundsTexel(i, CL_BOUNDS_SLICES);
  vec2 lo = vec2(block) + vec2(sl.x, 0.0);
  vec2 hi = vec2(block) + vec2(sl.y + 1.0, 1.0);
#else
  vec4 rc = clBoundsTexel(i, CL_BOUNDS_RECT);
  vec2 lo = vec2(block) + rc.xy;
  vec2 hi = vec2(block) + rc.zw + 1.0;
#endif
  gl_Position = clQuadVertex(gl_VertexID % 6, lo, hi, clTarget);
  vValue = clMaskValue(i);
  vBlock = block;
}
