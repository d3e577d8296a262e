#version 300 es
// Pass depthBounds, step 1 of 2: one fragment per tile column and pixel row reduces that row of
// the tile to the view depths [lo, hi] its geometry may lie at (half a depth step each way) and
// whether a pixel holds none; depthTiles.frag then reduces a tile's rows. Same result as one
// fragment per tile over all its pixels (min and max are exact), but the work is spread over
// tilesX x height fragments: a rasteriser that splits the target into bins per thread (llvmpipe:
// 64 x 64 pixels) ran the whole tilesX x tilesY target, every pixel of the depth, on one thread.
#include "common"
#include "grid"
#include "tiles"

// clDepth (the application's depth, red channel) and clDepthParams: tiles.glsl

// The float bits of lo and hi; lo's sign bit (a view depth is never negative) set when a pixel
// of the row holds no geometry. Two channels: this target has a texel per tile column and pixel
// row (RG32UI: 8 bytes each, 0.2 MB at 1280x720 with 31 px tiles).
layout(location = 0) out uvec2 clRowOut;

void main() {
  ivec2 r = ivec2(gl_FragCoord.xy); // (tile column, pixel row)
  int x0 = r.x * clGrid.w, x1 = min(x0 + clGrid.w, int(clScreen.x));
  float lo = 3.0e38, hi = 0.0;
  bool empty = false;
  for (int x = x0; x < x1; x++) {
    float z = texelFetch(clDepth, ivec2(x, r.y), 0).r;
    if (z == clDepthParams.x) { empty = true; continue; }
    // half a step of the depth buffer each way keeps the reduction conservative
    vec2 ab = clViewDepthsOf(z);
    lo = min(lo, ab.x);
    hi = max(hi, ab.y);
  }
  clRowOut = uvec2(floatBitsToUint(lo) | (empty ? 0x80000000u : 0u), floatBitsToUint(hi));
}
