#version 300 es
// Pass occupancy: one texel per (tile or slice, group of 32 mask words); bit j is set when word
// 32g + j has any light. Compaction and the overflow fallback then visit only those words.
#include "common"
#include "grid"
#include "masks"

uniform highp sampler2D clSource;   // the mask atlas being summarised
uniform highp sampler2D clSourceUp; // ... from clSplit on in each block (the slice masks' coarser levels)
uniform int clSplit;
uniform ivec4 clOccLayout;          // mask blocks per row, occupancy blocks per row, block w, block h

layout(location = 0) out highp uint clOccupancy;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  ivec2 bs = clOccLayout.zw;
  ivec2 b = p / bs;
  ivec2 local = p - b * bs;
  int g = b.x + b.y * clOccLayout.y;
  int n = min(32, clCounts.y - 32 * g);
  uint bits = 0u;
  for (int j = 0; j < n; j++) {
    ivec2 at = clAtlasTexel(32 * g + j, clOccLayout.x, bs, local);
    vec4 v = local.x < clSplit ? texelFetch(clSource, at, 0) : texelFetch(clSourceUp, at, 0);
    if (any(notEqual(v, vec4(0.0)))) bits |= 1u << uint(j);
  }
  clOccupancy = bits;
}
