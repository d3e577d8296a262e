#version 300 es
// Pass depthBounds, step 2: one fragment reduces the tile records to the scene's visible depth
// range and writes the slicing for it (sliceNear, sliceScale, log2(sliceNear), far) — the same
// four numbers as the clSlicing uniform, which stays in force when there is no geometry.
#include "common"
#include "grid"

uniform highp usampler2D clTileDepthIn;
uniform int clDepthValid;
layout(location = 0) out uvec4 clSlicingOut; // float bits

void put(vec4 v) { clSlicingOut = floatBitsToUint(v); }

void main() {
  if (clDepthValid == 0) { put(clSlicing); return; }
  float lo = 3.0e38, hi = 0.0;
  for (int y = 0; y < clGrid.y; y++) {
    for (int x = 0; x < clGrid.x; x++) {
      vec4 v = uintBitsToFloat(texelFetch(clTileDepthIn, ivec2(x, y), 0));
      if (v.z > 0.0) { lo = min(lo, v.x); hi = max(hi, v.y); }
    }
  }
  if (!(lo < 3.0e38) || clGrid.z == 1) { put(clSlicing); return; }
  float sn = max(clScreen.z, lo);
  float far = max(hi < 3.0e38 ? hi : clSlicing.w, sn * 1.0001);
  put(vec4(sn, float(clGrid.z - 1) / log2(far / sn), log2(sn), far));
}
