// Clustered lighting for the application's fragment shader (paste after #version and your
// precision statements; it sets highp defaults). Variants (cl.createForwardProgram picks them):
// CL_SPOTS 0 drops the spot cone code, CL_OVERFLOW 0 the mask walk (then a fragment that no
// record serves, its cluster over the capacity or no list at its depth, see below, walks every
// light instead: exact, slower).
// Functions:
//   vec3 clShade(ClSurface s)      lights of this fragment's cluster (GPU-made lists)
//   vec3 clShadeAll(ClSurface s)   every light, in store order (the brute-force reference)
//   vec3 clShadeAllPhysical(ClSurface s)  every light, inverse-square, no range (the physical reference)
//   CL_FOR_EACH_LIGHT(fragCoord, position, i, statements)   run statements for each light i of
//                                  the cluster (the fast way to walk it yourself: below)
//   ClCursor clBegin(vec2 fragCoord, vec3 position); bool clNext(inout ClCursor c)
//                                  walk the cluster's lights yourself with a cursor (c.light, i
//                                  above: the light's place in the store, for clFetchLight; the
//                                  application's index only with lightOrder 'given':
//                                  src/lightStore.js); slower in software renderers
//   vec3 clShadeLightIndex(ClSurface s, int i)   light i at s; ClShading clPrepare(ClSurface s) and
//   vec3 clShadeIndexAt(ClShading p, int i)      the same with the per-surface terms computed once
// A fragment walks its cluster's record, skipping (unfetched) every light whose depths miss the
// fragment's depth step (records.glsl). It walks the tile's mask AND its fine slice's mask
// instead (a superset, ascending: exact, slower) where the record cannot serve it: the cluster
// holds more lights than the record (overflow), or, with depth-aware culling, the fragment lies
// in front of the depths its tile's lists serve (a surface the depth did not see, in front of
// the opaque one). A fragment behind them, in a tile whose every pixel shows geometry, is hidden
// by the opaque surface at its pixel: it takes the tile's last list (tiles.glsl clClusterSlot).
// Where update()'s depth may be read while shading (its skipHidden: depthPrepass()'s depth
// without MSAA), a fragment beyond the depth of its own pixel is hidden too: it gets no light
// and walks nothing (tiles.glsl clHidden; the image is the same, since it is never seen).
#include "common"
#include "grid"
#include "lights"
#include "masks"
#include "tiles"
#include "records"
#include "brdf"

uniform highp usampler2DArray clRecords;

struct ClCursor {
  int light;      // current light's place in the store (valid after clNext returned true)
  int count;      // lights in the cluster (may exceed the capacity, clCapacity())
  bool overflow;  // walking the masks instead of the record (overflow, or no list for this depth)
  ivec2 record;   // the record's texel
  uint place;     // the entry bits of the fragment's part of its tile and depth step (records.glsl clPlaceBits)
  int k;          // next record entry
  ivec2 tile;
  int slice;      // the cluster within its tile (the slice, without depth-aware culling); -1: no list
  int fine;       // the fragment's fine slice
  int group;      // mask walk state
  uint words;
  int word;
  int chan;
  uvec4 bits;     // the record's current layer (record walk), the mask word's bits (mask walk)
};

// The cell of a shaded point: tile, fine slice, the cluster slot in the tile (-1: no list), its
// view depth and its part (column, row) of the tile (grid.glsl clPartOfPixel). The tile is that of
// the point's own projection, not of the pixel: one point then decides tile and slice, even where
// interpolation drifts from the pixel centre (huge clipped triangles on very large viewports).
// Normally the two agree to a fraction of a pixel. hidden: behind the depth of its pixel (clHidden).
struct ClCell { ivec2 tile; int fine; int slot; float depth; uvec2 sub; bool hidden; };

ClCell clCellOf(vec2 fragCoord, vec3 position) {
  vec3 v = (clView * vec4(position, 1.0)).xyz;
  float d = -v.z;
  vec2 p = d > 0.0 ? vec2(clPixelX(v.x / d), clPixelY(v.y / d)) : fragCoord;
  p = clamp(p, vec2(0.0), clScreen.xy - 0.5); // clamp first: int() of a huge float is undefined
  ivec2 t = clTileOfPixel(p);
  int f = clFineSliceOfDepth(d);
  // A point at or behind the eye (float rounding at the near plane) lies in no part's box (they
  // lie in front of it, records.glsl): it walks the masks.
  return ClCell(t, f, d > 0.0 ? clClusterSlot(clTileOf(t), d, f) : -1, d, clPartOfPixel(t, p), d > 0.0 && clHidden(fragCoord, d));
}

// The fragment's depth step in a record whose first texel is h.
uint clStepIn(uvec4 h, float d) { return clDepthStep(d, uintBitsToFloat(h.y), uintBitsToFloat(h.z)); }

ClCursor clBegin(vec2 fragCoord, vec3 position) {
  ClCursor c;
  ClCell cell = clCellOf(fragCoord, position);
  c.tile = cell.tile;
  c.fine = cell.fine;
  c.slice = cell.slot;
  c.record = clRecordTexel(c.tile.x + clGrid.x * c.tile.y, max(c.slice, 0));
  uvec4 h = texelFetch(clRecords, ivec3(c.record, 0), 0);
  c.place = clPlaceBits(cell.sub, clStepIn(h, cell.depth));
  c.count = clCounts.x == 0 || c.slice < 0 || cell.hidden ? 0 : int(h.x);
  c.overflow = clCounts.x > 0 && !cell.hidden && (c.slice < 0 || c.count > clCapacity());
  c.k = 0;
  c.light = -1;
  c.group = -1;
  c.words = 0u;
  c.word = 0;
  c.chan = 4;
  // The record walk takes channel x and rotates the layer (as CL_FOR_EACH_LIGHT does); entry 0 is
  // the header layer's last channel.
  c.bits = h.wxyz;
  return c;
}

bool clNext(inout ClCursor c) {
  if (!c.overflow) {
    while (c.k < c.count) {
      int u = clRecordUint(c.k++);
      if ((u & 3) == 0) c.bits = texelFetch(clRecords, ivec3(c.record, u >> 2), 0); // the next layer: one fetch per 4 entries
      uint e = c.bits.x;
      c.bits = c.bits.yzwx;
      if (clEntryHolds(e, c.place)) { c.light = clEntryLight(e); return true; }
    }
    return false;
  }
#if CL_OVERFLOW
  // The record cannot serve this fragment: walk the tile AND fine-slice masks (a superset,
  // ascending). Slower, never drops a light. One of the three deliberate copies of the mask
  // walk (see compact.frag): change all three together.
  while (true) {
    if (c.chan < 4) {
      uint b = c.bits[c.chan];
      if (b != 0u) {
        uint lb = clLowestBit(b);
        c.bits[c.chan] = b ^ lb;
        c.light = c.word * CL_BITS_PER_TEXEL + c.chan * CL_BITS + clBitIndex(lb);
        return true;
      }
      c.chan++;
    } else if (c.words != 0u) {
      uint wb = clLowestBit(c.words);
      c.words ^= wb;
      c.word = 32 * c.group + clBitIndex(wb);
      c.bits = clTileWord(c.tile, c.word) & clFineSliceWord(c.fine, c.word);
      c.chan = 0;
    } else {
      c.group++;
      if (c.group >= clCounts.z) return false;
      c.words = clGroupWords(c.tile, 0, c.fine, c.group);
    }
  }
  return false;
#else
  // Variant without the mask walk: every light, in index order (exact, slower).
  if (c.k >= clCounts.x) return false;
  c.light = c.k++;
  return true;
#endif
}

// Light i at a prepared surface (clPrepare). Fetches the light's first texel and tests the range
// before the others (the third, the cone, only for a spot): most candidates of a list (and
// nearly all lights of the brute-force loop) end there. The shading loops below prepare the
// surface once, not once per light (measured: the forward pass 12-15 % faster in SwiftShader,
// with pow() gone from the Fresnel term).
vec3 clShadeIndexAt(ClShading s, int i) {
  ivec2 p = clLightTexel(i);
  vec4 a = texelFetch(clLights, p, 0);
  vec3 toL = a.xyz - s.position;
  float d2 = dot(toL, toL);
  if (!(d2 < a.w * a.w)) return vec3(0.0);
  vec4 b = texelFetch(clLights, p + ivec2(1, 0), 0);
  vec4 c = vec4(0.0);
#if CL_SPOTS
  if (clIsSpot(b.w)) c = texelFetch(clLights, p + ivec2(2, 0), 0); // a point light has no cone to fetch
#endif
  return clShadeInRange(s, ClLight(a.xyz, a.w, b.xyz, b.w, c.xyz, c.w), toL, d2);
}
// Light i at surface s (for walks of your own, CL_FOR_EACH_LIGHT or clBegin/clNext; prepare once
// and call clShadeIndexAt where you shade many lights).
vec3 clShadeLightIndex(ClSurface s, int i) { return clShadeIndexAt(clPrepare(s), i); }

// The same walk as clBegin/clNext, written out as plain loops: a cursor passed `inout` is copied
// in and out on every call, and in SwiftShader that copying cost more than the lighting
// (measured: the walk alone 240-345 ms of a 310-390 ms frame at 4,096 lights).
//   CL_FOR_EACH_LIGHT(fragCoord, position, LIGHT, STATEMENTS)
// runs STATEMENTS once for each light of the fragment's cluster, ascending, with `int LIGHT` the
// light's place in the store (as c.light of clNext; clShadeIndexAt / clFetchLight take it).
// STATEMENTS may not break, continue or return (they are the walk's loop bodies) and, being a
// macro argument, may hold commas only inside parentheses and no preprocessor directive. The
// general chunk compiles them twice, in the record walk and in the mask walk (code length is what
// software renderers pay for: docs/benchmark.md), the variant without the mask walk once. The
// macro is an `if` block: give it its own statement (not `if (c) CL_FOR_EACH_LIGHT(...) else ...`).
// It expands where it is used, so a macro of yours defined before that point and named like a
// name of its body (the clW* names, or the ClCell fields tile, fine, slot, depth, sub, hidden)
// would rewrite it. clShade is this walk; so
// is the three.js adapter's loop (src/three/shader.js).
// A fragment with no list at its depth, or whose cluster holds more lights than its record,
// walks the tile's AND the fine slice's masks instead (CL_WALK_MASKS_: a superset, ascending,
// never drops a light); the variant without the mask walk (CL_OVERFLOW 0) walks every light in
// the record walk's loop.
// Entries come from the current layer's first channel, the layer rotated after each: the
// channel picked by a variable (t[u & 3]) cost 9-10 ms more of a 100-120 ms forward pass in
// SwiftShader (4,096 plaza lights, 320x180); four fixed channels a step (unrolled) cost 3-5 ms
// more at 256 lights (five copies of the shading code). Entry 0 is the header layer's last
// channel (the header is CL_RECORD_HEADER_UINTS = 3 uints). SwiftShader runs the shading code
// under a lane mask even where no lane takes the branch: the loop costs per entry walked,
// nearly as much for a skipped light as for a shaded one (docs/benchmark.md).
#if CL_RECORD_HEADER_UINTS != 3
#error CL_FOR_EACH_LIGHT takes entry 0 from the header layer's last channel (passes/layout.js RECORD_HEADER_UINTS)
#endif
// No lights: one branch, nothing fetched. A hidden fragment (clHidden) gets no light and walks
// nothing. BODY runs with the fragment's cell (clWCell), its record's texel (clWRec), the record's
// header layer (clWT) and the count (clWCount; over the capacity: the record cannot serve it).
// BODY, a macro argument, may hold commas only inside parentheses.
#define CL_WALK_(FRAGCOORD, POSITION, BODY) \
  if (clCounts.x > 0) { \
    ClCell clWCell = clCellOf(FRAGCOORD, POSITION); \
    if (!clWCell.hidden) { \
      ivec2 clWRec = clRecordTexel(clWCell.tile.x + clGrid.x * clWCell.tile.y, max(clWCell.slot, 0)); \
      uvec4 clWT = texelFetch(clRecords, ivec3(clWRec, 0), 0); \
      int clWCount = clWCell.slot < 0 ? clCapacity() + 1 : int(clWT.x); \
      BODY \
    } \
  }
// The record walk: its entries, skipping (unfetched) those whose parts or depth steps miss the
// fragment's. ALL: walk every light in store order instead, in the same loop (its place bits 0,
// which every entry holds; the light the loop's counter): the variant without the mask walk
// does so where the record cannot serve the fragment. The general chunk passes false.
#define CL_WALK_RECORD_(ALL, LIGHT, STATEMENTS) \
  bool clWAll = ALL; \
  uint clWQ = clWAll ? 0u : clPlaceBits(clWCell.sub, clStepIn(clWT, clWCell.depth)); \
  int clWN = clWAll ? clCounts.x : clWCount; \
  int clWLayers = clWAll ? 0 : -1; \
  clWT = clWT.wxyz; \
  for (int clWK = 0; clWK < clWN; clWK++) { \
    int clWU = clRecordUint(clWK); \
    if ((clWU & 3) == 0) clWT = texelFetch(clRecords, ivec3(clWRec, (clWU >> 2) & clWLayers), 0); \
    uint clWE = clWT.x; \
    clWT = clWT.yzwx; \
    if (clEntryHolds(clWE, clWQ)) { \
      int LIGHT = clWAll ? clWK : clEntryLight(clWE); \
      STATEMENTS \
    } \
  }
#if CL_OVERFLOW
// The third deliberate copy of the mask walk (see compact.frag).
#define CL_WALK_MASKS_(CELL, LIGHT, STATEMENTS) \
  for (int clWG = 0; clWG < clCounts.z; clWG++) { \
    uint clWWords = clGroupWords(CELL.tile, 0, CELL.fine, clWG); \
    while (clWWords != 0u) { \
      uint clWWb = clLowestBit(clWWords); \
      clWWords ^= clWWb; \
      int clWW = 32 * clWG + clBitIndex(clWWb); \
      uvec4 clWBits = clTileWord(CELL.tile, clWW) & clFineSliceWord(CELL.fine, clWW); \
      for (int clWCh = 0; clWCh < 4; clWCh++) { \
        uint clWB = clWBits[clWCh]; \
        while (clWB != 0u) { \
          uint clWLb = clLowestBit(clWB); \
          clWB ^= clWLb; \
          int LIGHT = clWW * CL_BITS_PER_TEXEL + clWCh * CL_BITS + clBitIndex(clWLb); \
          STATEMENTS \
        } \
      } \
    } \
  }
#define CL_FOR_EACH_LIGHT(FRAGCOORD, POSITION, LIGHT, STATEMENTS) \
  CL_WALK_(FRAGCOORD, POSITION, \
    if (clWCount > clCapacity()) { CL_WALK_MASKS_(clWCell, LIGHT, STATEMENTS) } \
    else { CL_WALK_RECORD_(false, LIGHT, STATEMENTS) })
#else
// Without the mask walk (CL_OVERFLOW 0: the variant for frames with few lights or none over the
// capacity, src/frame.js ALL_WALK_LIGHTS): one loop, one copy of STATEMENTS; a fragment its record cannot serve
// (overflow, or no list at its depth) walks every light. SwiftShader runs a loop's body at least
// once even where no lane enters it, so the mask walk's loops cost their code in every fragment.
#define CL_FOR_EACH_LIGHT(FRAGCOORD, POSITION, LIGHT, STATEMENTS) \
  CL_WALK_(FRAGCOORD, POSITION, CL_WALK_RECORD_(clWCount > clCapacity(), LIGHT, STATEMENTS))
#endif

vec3 clShade(ClSurface s) {
  ClShading p = clPrepare(s);
  vec3 sum = vec3(0.0);
  CL_FOR_EACH_LIGHT(gl_FragCoord.xy, s.position, clI, sum += clShadeIndexAt(p, clI);)
  return sum;
}

vec3 clShadeAll(ClSurface s) {
  vec3 sum = vec3(0.0);
  ClShading p = clPrepare(s);
  for (int i = 0; i < clCounts.x; i++) sum += clShadeIndexAt(p, i);
  return sum;
}

// Every light with inverse-square falloff and no range: what the range cut-off approximates.
vec3 clShadeAllPhysical(ClSurface s) {
  vec3 sum = vec3(0.0);
  for (int i = 0; i < clCounts.x; i++) sum += clShadeLightPhysical(s, clFetchLight(i));
  return sum;
}
