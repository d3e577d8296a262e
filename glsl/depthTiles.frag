#version 300 es
// Pass depthBounds, step 2 of 2: one fragment per tile reads the tile's rows as depthRows.frag
// reduced them from the application's depth texture and writes what the tile's lists serve
// (tiles.glsl): the view depths [lo, hi] of its geometry, widened by the depth buffer's
// quantisation and by float32 rounding of positions far from the origin, their fine slices and
// the clusters over them.
//   CL_DEPTH_CULLING 1 "behind": a visible fragment lies in front of its pixel's opaque depth, so
//     lo = 0 (everything in front too; a pixel without geometry: everything behind as well);
//   CL_DEPTH_CULLING 2 "range": [nearest, farthest] of the geometry, no clusters where none.
// Either way a fragment outside [lo, hi] is shaded by the mask walk (clustered.glsl; every light in
// the variant without it): exact. Both widen by clDepthWiden when that variant is in use (below).
#include "common"
#include "grid"
#include "tiles"

uniform highp usampler2D clDepthRows; // depthRows.frag: (lo | empty << 31, hi) float bits per tile column and pixel row
uniform int clDepthValid;         // 0: no depth this frame, every depth is possible
// Widen the depths by this fraction each way (src/frame.js): 1/16 in the frames whose forward
// variant walks every light for a fragment without a list, while a program of
// createForwardProgram() is alive to use it; else 0. A 2x2 quad's helper lanes
// (off the triangle, their results unused) extrapolate its position, often in front of or behind
// every depth of the tile; SwiftShader runs a quad's loop as long as its longest lane's, so one
// such lane made its quad walk every light (plaza, 256 lights, 320x180: ~600 pixels, the forward
// pass 10.4 -> 15.3 ms). With 1/16, 18 such pixels were left (docs/benchmark.md, "A loop's body").
uniform float clDepthWiden;

layout(location = 0) out uvec4 clTileOut;


uvec4 clEncodeTile(float lo, float hi, bool covered) {
  if (!(lo <= hi)) return uvec4(floatBitsToUint(3.0e38), floatBitsToUint(0.0), 0u, 0u);
  int s0 = clFineSliceOfDepth(lo), s1 = hi >= 3.0e38 ? clFineSlices() - 1 : clFineSliceOfDepth(hi);
  int m = 0;
  while ((s1 >> m) - (s0 >> m) + 1 > clGrid.z) m++;
  int n = (s1 >> m) - (s0 >> m) + 1;
  return uvec4(floatBitsToUint(lo), floatBitsToUint(hi), uint(s0) | (uint(s1) << 12) | (uint(m) << 24) | (covered ? 0x40000000u : 0u), uint(n));
}

void main() {
  ivec2 t = ivec2(gl_FragCoord.xy);
  if (clDepthValid == 0) { clTileOut = clEncodeTile(0.0, 3.0e38, false); return; }
  int y0 = t.y * clGrid.w, y1 = min(y0 + clGrid.w, int(clScreen.y));
  float lo = 3.0e38, hi = 0.0;
  bool empty = false;
  for (int y = y0; y < y1; y++) {
    uvec2 row = texelFetch(clDepthRows, ivec2(t.x, y), 0).xy;
    lo = min(lo, uintBitsToFloat(row.x & 0x7FFFFFFFu));
    hi = max(hi, uintBitsToFloat(row.y));
    empty = empty || row.x >= 0x80000000u;
  }
  // A shaded point's depth comes from its float32 position, which is off by a few ulps of its
  // distance from the origin: widen by the eye's distance from the origin (clView's translation,
  // |clView[3].xyz| in clProjZ.z, the frame's: tiles.glsl clBeyond reads the same) and the depth
  // itself, relative 2^-20 each.
  float slack = (clProjZ.z + hi) * (1.0 / 1048576.0);
  float far = hi >= 3.0e38 ? hi : hi * (1.0 + clDepthWiden) + slack;
#if CL_DEPTH_CULLING == 1
  clTileOut = clEncodeTile(0.0, empty ? 3.0e38 : far, !empty);
#else
  clTileOut = clEncodeTile(max(0.0, lo * (1.0 - clDepthWiden) - slack), far, !empty);
#endif
}
