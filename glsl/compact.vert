#version 300 es
// Pass compact: one vertex per cluster, transform feedback. AND the tile and slice masks,
// walk the set bits in ascending order, keep the lights that pass the cluster box test, and
// write the record {count, 16-bit indices...}. Ascending order is what makes the clustered
// image equal the brute-force loop (same additions in the same order).
// The record layout is records.glsl's (passes/layout.js).
#include "common"
#include "grid"
#include "masks"
#include "tests"
#include "boundsRecord"
#include "records"
#include "depth"

CL_RECORD_OUTPUTS

bool clCandidate(int i, vec4 slopes, vec2 depths) {
  vec4 sph = clBoundsTexel(i, CL_BOUNDS_SPHERE);
  vec4 sl = clBoundsTexel(i, CL_BOUNDS_SLICES);
  vec4 apex = vec4(0.0), axis = vec4(0.0);
  if (clIsSpot(sl.z)) { apex = clBoundsTexel(i, CL_BOUNDS_APEX); axis = clBoundsTexel(i, CL_BOUNDS_AXIS); }
  return clLightMeetsCluster(slopes, depths, sph, sl.zw, apex, axis.xyz);
}

void main() {
  gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
  gl_PointSize = 1.0;
  int c = gl_VertexID;
  int tiles = clGrid.x * clGrid.y;
  ivec2 t = ivec2(c % clGrid.x, (c % tiles) / clGrid.x);
  int s = c / tiles;
  vec4 slopes = clTileSlopes(t);
  vec2 depths = clSliceDepthRange(s);
  uvec4 rec[CL_RECORD_TEXELS];
  for (int k = 0; k < CL_RECORD_TEXELS; k++) rec[k] = uvec4(0u);
  uint count = 0u;
  int groups = clCounts.z;
#if CL_DEPTH_CULLING
  // A cluster whose depths hold none of the tile's geometry needs no list: skip all its work.
  vec2 tr = clTileDepthRange(t);
  if (depths.x > tr.y * (1.0 + CL_D_REL) || (depths.y >= 0.0 && depths.y < tr.x * (1.0 - CL_D_REL))) groups = 0;
#endif
  // The mask walk (occupied words, tile AND slice bits, ascending). Written out three times on
  // purpose, here and twice in clustered.glsl (clNext, clShade): GLSL has no callbacks, and a
  // cursor passed inout costs more than the work in SwiftShader. A change to one is a change to all.
  for (int g = 0; g < groups; g++) {
    uint words = clGroupWords(t, s, g);
    while (words != 0u) {
      uint wb = clLowestBit(words);
      words ^= wb;
      int w = 32 * g + clBitIndex(wb);
      uvec4 bits = clTileWord(t, w) & clSliceWord(s, w);
      for (int ch = 0; ch < 4; ch++) {
        uint b = bits[ch];
        while (b != 0u) {
          uint lb = clLowestBit(b);
          b ^= lb;
          int i = w * CL_BITS_PER_TEXEL + ch * CL_BITS + clBitIndex(lb);
          if (clCandidate(i, slopes, depths)) {
            if (count < uint(CL_CAPACITY)) {
              int k = int(count);
              int u = clRecordUint(k);
              rec[u >> 2][u & 3] |= clRecordBits(i, k);
            }
            count++;
          }
        }
      }
    }
  }
  rec[0].x = count;
  CL_RECORD_WRITE
}
