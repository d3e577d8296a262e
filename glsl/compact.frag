#version 300 es
// Pass compact: one fragment per cluster (compact.vert). AND the tile's mask with the slice
// mask of the cluster's run of fine slices, walk the set bits in ascending order, keep the
// lights whose sphere (and cone) meet the cluster's box, and write the record (records.glsl),
// each light with the depth steps of the cluster its sphere touches: this pass's
// CL_PASS_LAYERS layers of it, uints [4 CL_PASS_LAYERS clPass, ...). Pass 0 writes the header
// too; a later pass starts only for clusters whose count (clCounts0, the count layer
// copied after pass 0) reaches its part, resumes the walk after the last light the pass before
// wrote (clResume, that pass's last layer, copied), and stops when its part is full: every
// candidate is tested once however many passes the record takes. Ascending order is what
// makes the clustered image equal the brute-force loop (same additions in the same order).
#include "common"
#include "grid"
#include "masks"
#include "levels"
#include "tests"
#include "boundsRecord"
#include "tiles"
#include "records"

uniform int clPass;
uniform highp usampler2D clCounts0;
uniform highp usampler2D clResume;

flat in ivec2 vTile;
flat in int vTileIndex;

CL_RECORD_OUTPUTS

// Does light i meet the cluster? Its entry's depth steps go to `steps` (those of its sphere's
// depths inside the tile's pyramid, tests.glsl clSphereDepthsInTile), computed only for a light
// the cluster keeps. The sphere first: most candidates end there, before the light's other
// texels are fetched.
bool clCandidate(int i, vec4 slopes, vec2 depths, out uvec2 steps) {
  vec4 sph = clBoundsTexel(i, CL_BOUNDS_SPHERE);
  vec3 lo, hi;
  steps = uvec2(0u);
  if (!clSphereMeetsCluster(slopes, depths, sph, lo, hi)) return false;
  vec4 sl = clBoundsTexel(i, CL_BOUNDS_SLICES);
  if (clIsSpot(sl.z) && !clConeMeetsBox(lo, hi, sl.zw, clBoundsTexel(i, CL_BOUNDS_APEX), clBoundsTexel(i, CL_BOUNDS_AXIS).xyz)) return false;
  vec2 d = clSphereDepthsInTile(slopes, sph);
  steps = clDepthSteps(d.x, d.y, depths.x, depths.y);
  return true;
}

void main() {
  ivec2 at = ivec2(gl_FragCoord.xy) - clRecordTexel(vTileIndex, 0);
  int j = 2 * at.x + at.y;
  // This pass holds entries [kLo, kHi) (uint u = CL_RECORD_HEADER_UINTS + k, 4 uints a layer).
  int uLo = 4 * CL_PASS_LAYERS * clPass;
  int kLo = max(0, uLo - CL_RECORD_HEADER_UINTS), kHi = min(clCapacity(), uLo + 4 * CL_PASS_LAYERS - CL_RECORD_HEADER_UINTS);
  // A later pass has nothing to do where the count does not reach its part. (Not a discard: a
  // discarded lane still runs the loops below in SwiftShader; a loop bound of 0 does not.)
  bool todo = clPass == 0 || int(texelFetch(clCounts0, ivec2(gl_FragCoord.xy), 0).x) > kLo;
  // the last light the pass before wrote (the last entry of its last layer); -1 in pass 0
  int last = clPass == 0 || !todo ? -1 : clEntryLight(texelFetch(clResume, ivec2(gl_FragCoord.xy), 0).w);
  ClTile ti = clTileOf(vTile);
  if (j >= ti.n) { CL_RECORD_ZERO return; } // the second row of an odd last column: no cluster
  vec4 cs = clClusterSlices(ti, j);
  int m = ti.m, run = (ti.s0 >> m) + j;
  vec4 slopes = clTileSlopes(vTile);
  uvec4 rec[CL_PASS_LAYERS];
  for (int k = 0; k < CL_PASS_LAYERS; k++) rec[k] = uvec4(0u);
  int count = clPass == 0 ? 0 : kLo;
  // The mask walk (occupied words, tile AND slice bits, ascending). Written out three times on
  // purpose, here and twice in clustered.glsl (clNext, clShade): GLSL has no callbacks, and a
  // cursor passed inout costs more than the work in SwiftShader. A change to one is a change to all.
  int groups = todo ? clCounts.z : 0;
  for (int g = (last + 1) / (32 * CL_BITS_PER_TEXEL); g < groups && (clPass == 0 || count < kHi); g++) {
    uint words = clGroupWords(vTile, m, run, g);
    while (words != 0u) {
      uint wb = clLowestBit(words);
      words ^= wb;
      int w = 32 * g + clBitIndex(wb);
      if ((w + 1) * CL_BITS_PER_TEXEL <= last + 1) continue; // walked by the passes before
      uvec4 bits = clTileWord(vTile, w) & clSliceWord(m, run, w);
      for (int ch = 0; ch < 4; ch++) {
        uint b = bits[ch];
        while (b != 0u) {
          uint lb = clLowestBit(b);
          b ^= lb;
          int i = w * CL_BITS_PER_TEXEL + ch * CL_BITS + clBitIndex(lb);
          if (i <= last) continue;
          uvec2 steps;
          if (clCandidate(i, slopes, cs.zw, steps)) {
            if (count >= kLo && count < kHi) {
              int u = clRecordUint(count) - uLo;
              rec[u >> 2][u & 3] = clEntry(i, steps);
            }
            count++;
          }
        }
      }
    }
  }
  if (clPass == 0) rec[0].xyz = uvec3(uint(count), floatBitsToUint(cs.z), floatBitsToUint(cs.w));
  CL_RECORD_WRITE
}
