#version 300 es
// Pass stats: what the compaction pass made this frame, reduced on the GPU to one texel for the
// grid and capacity controller (src/adaptive.js), read back asynchronously frames later.
//   CL_STATS_ROWS 1: one fragment per row of the records, over the count layer (records.glsl);
//   CL_STATS_ROWS 0: one fragment over those rows.
// Output, as uints: largest count, sum of counts, clusters with a light, clusters over capacity.
#include "common"
#include "grid"
#include "records"

uniform highp usampler2DArray clRecords;
uniform highp usampler2D clStatsRows;
uniform ivec2 clStatsSize; // the records' width and height
layout(location = 0) out uvec4 clStats;

void main() {
  uvec4 s = uvec4(0u);
#if CL_STATS_ROWS
  int y = int(gl_FragCoord.y);
  uint cap = uint(clCapacity());
  for (int x = 0; x < clStatsSize.x; x++) {
    uint n = texelFetch(clRecords, ivec3(x, y, 0), 0).x;
    s = uvec4(max(s.x, n), s.y + n, s.z + (n > 0u ? 1u : 0u), s.w + (n > cap ? 1u : 0u));
  }
#else
  for (int y = 0; y < clStatsSize.y; y++) {
    uvec4 r = texelFetch(clStatsRows, ivec2(0, y), 0);
    s = uvec4(max(s.x, r.x), s.yzw + r.yzw);
  }
#endif
  clStats = s;
}
