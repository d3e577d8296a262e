#version 300 es
// Pass compact: one fragment per cluster (compact.vert). AND the tile's mask with the slice
// mask of the cluster's run of fine slices, walk the set bits in ascending order, keep the
// lights whose sphere (and cone) meet the cluster's box, and write the record (records.glsl),
// each light with the parts of the tile its sphere meets inside the cluster and the depth steps
// it touches: this pass's clPassLayers layers of it, uints [4 clPassLayers clPass, ...). Pass 0
// writes the header too.
// A record of more layers than one pass writes is made by a chain of passes: each pass then
// writes one layer fewer and its last render target carries the walk's state (entries found,
// the last light written) to the next, which resumes the walk after that light. A pass stops
// when its part is full, so every candidate is tested once however many passes the record
// takes; only the part that ends at the capacity walks on to the end, to count every light (the
// overflow test and the statistics want the true count). The count in the header is then pass
// 0's; compactCount.frag writes the chain's final one over it.
// Ascending order is what makes the clustered image equal the brute-force loop (same additions
// in the same order).
#include "common"
#include "grid"
#include "masks"
#include "levels"
#include "tests"
#include "boundsRecord"
#include "tiles"
#include "records"

uniform int clPass;       // the pass of a chain (compact.vert reads these three too)
uniform int clPassLayers; // record layers a pass writes: CL_PASS_LAYERS, or one fewer in a chain
uniform highp usampler2D clState; // a chain's state after the pass before: (entries found, last light written)

flat in ivec2 vTile;
flat in int vTileIndex;

CL_RECORD_OUTPUTS

// Does light i meet the cluster? The sphere first: most candidates end there, before the
// light's other texels are fetched.
bool clCandidate(int i, vec4 slopes, vec2 depths) {
  vec4 sph = clBoundsTexel(i, CL_BOUNDS_SPHERE);
  vec3 lo, hi;
  if (!clSphereMeetsCluster(slopes, depths, sph, lo, hi)) return false;
#if CL_SPOTS
  // (The variant without spots, for a store that holds none: SwiftShader runs the cone test under
  // a lane mask for point lights too, 12 % of compaction at 16,384 plaza lights.)
  vec4 sl = clBoundsTexel(i, CL_BOUNDS_SLICES);
  if (clIsSpot(sl.z) && !clConeMeetsBox(lo, hi, sl.zw, clBoundsTexel(i, CL_BOUNDS_APEX), clBoundsTexel(i, CL_BOUNDS_AXIS).xyz)) return false;
#endif
  return true;
}

void main() {
  ivec2 at = ivec2(gl_FragCoord.xy) - clRecordTexel(vTileIndex, 0);
  int j = 2 * at.x + at.y;
  // This pass holds entries [kLo, kHi) (uint u = CL_RECORD_HEADER_UINTS + k, 4 uints a layer).
  int uLo = 4 * clPassLayers * clPass;
  int kLo = clPartStart(clPass, clPassLayers), kHi = min(clCapacity(), clPartStart(clPass + 1, clPassLayers));
  bool chain = clPassLayers < CL_PASS_LAYERS;
  // The part that ends at the capacity counts on to the end; the others stop when full.
  int stop = kHi >= clCapacity() ? 0x7FFFFFFF : kHi;
  uvec2 state = clPass == 0 ? uvec2(0u) : texelFetch(clState, ivec2(gl_FragCoord.xy), 0).xy;
  // A later pass has work only where the pass before filled its part (compact.vert draws only the
  // tiles where one did). (Not a discard: a discarded lane still runs the loops below in
  // SwiftShader; a loop bound of 0 does not.)
  bool todo = clPass == 0 || int(state.x) >= kLo;
  int last = clPass == 0 || !todo ? -1 : int(state.y); // the last light the pass before wrote
  ClTile ti = clTileOf(vTile);
  if (j >= ti.n) { CL_RECORD_ZERO return; } // the second row of an odd last column: no cluster
  vec4 cs = clClusterSlices(ti, j);
  int m = ti.m, run = (ti.s0 >> m) + j;
  vec4 slopes = clTileSlopes(vTile);
  uvec4 rec[CL_PASS_LAYERS];
  for (int k = 0; k < CL_PASS_LAYERS; k++) rec[k] = uvec4(0u);
  int count = clPass == 0 ? 0 : todo ? kLo : int(state.x);
  int wrote = last, first = count; // entries [first, min(count, kHi)) are this pass's
  // The mask walk (occupied words, tile AND slice bits, ascending). Written out three times on
  // purpose, here and twice in clustered.glsl (clNext, CL_WALK_MASKS_): GLSL has no callbacks, and a
  // cursor passed inout costs more than the work in SwiftShader. A change to one is a change to all.
  int groups = todo ? clCounts.z : 0;
  int lw = clDivMod(last + 1, CL_BITS_PER_TEXEL).x; // words below lw were walked by the passes before
  for (int g = lw >> 5; g < groups && count < stop; g++) {
    uint words = clGroupWords(vTile, m, run, g);
    int wl = lw - 32 * g;
    if (wl > 0) words &= wl >= 32 ? 0u : ~((1u << uint(wl)) - 1u);
    while (words != 0u && count < stop) {
      uint wb = clLowestBit(words);
      words ^= wb;
      int w = 32 * g + clBitIndex(wb);
      uvec4 bits = clTileWord(vTile, w) & clSliceWord(m, run, w);
      for (int ch = 0; ch < 4; ch++) {
        // lights up to `last` were walked by the passes before: cleared, not stepped over (in
        // SwiftShader a skipped step costs what a tested one does)
        int r = last - w * CL_BITS_PER_TEXEL - ch * CL_BITS;
        uint b = bits[ch] & (r < 0 ? 0xFFFFFFFFu : r >= CL_BITS - 1 ? 0u : ~((2u << uint(r)) - 1u));
        while (b != 0u && count < stop) {
          uint lb = clLowestBit(b);
          b ^= lb;
          int i = w * CL_BITS_PER_TEXEL + ch * CL_BITS + clBitIndex(lb);
          if (clCandidate(i, slopes, cs.zw)) {
            if (count < kHi) {
              int u = clRecordUint(count) - uLo;
              rec[u >> 2][u & 3] = uint(i);
              wrote = i;
            }
            count++;
          }
        }
      }
    }
  }
  // The masks of each light written (records.glsl), after the walk: inside it SwiftShader ran
  // this for every candidate (under a lane mask), 10-17 ms more of a 30 ms pass at 4,096 plaza
  // lights; here it runs for the lights kept.
  ClParts parts = clTileParts(vTile, slopes);
  for (int k = first; k < min(count, kHi); k++) {
    int u = clRecordUint(k) - uLo;
    int i = int(rec[u >> 2][u & 3]);
    vec4 sph = clBoundsTexel(i, CL_BOUNDS_SPHERE);
    vec2 d = clSphereDepthsInTile(slopes, sph), ab = clSphereDepthsInCluster(cs.zw, sph);
    ClPartBoxes boxes = clPartBoxes(parts, ab);
    uint pm = clSpherePartMask(boxes, sph, ab);
#if CL_SPOTS
    vec4 sl = clBoundsTexel(i, CL_BOUNDS_SLICES);
    if (clIsSpot(sl.z)) pm = clConePartMask(pm, boxes, ab, clCutMargin(sph), sl.zw, clBoundsTexel(i, CL_BOUNDS_APEX), clBoundsTexel(i, CL_BOUNDS_AXIS).xyz);
#endif
    rec[u >> 2][u & 3] = clEntry(i, pm, clDepthSteps(d.x, d.y, cs.z, cs.w));
  }
  if (clPass == 0) rec[0].xyz = uvec3(uint(count), floatBitsToUint(cs.z), floatBitsToUint(cs.w));
  if (chain) rec[CL_PASS_LAYERS - 1] = uvec4(uint(count), uint(max(wrote, 0)), 0u, 0u);
  CL_RECORD_WRITE
}
