// What each tile's lists serve (src/reference/grid.js tileClusters): the view depths [lo, hi],
// their fine slices [s0, s1], the level m (clusters are aligned runs of 2^m fine slices) and the
// number of clusters n. Without depth-aware culling every tile is the plain tile: all depths,
// cluster j = slice j. With it the depthBounds pass writes one RGBA32UI texel per tile:
//   x, y: float bits of lo and hi (hi = 3e38: unbounded), z: s0 | s1 << 12 | m << 24 | covered << 30, w: n.
// covered: every pixel of the tile shows geometry in the depth (none is at the cleared value).
struct ClTile { float lo; float hi; int s0; int s1; int m; int n; bool covered; };

#if CL_DEPTH_CULLING
uniform highp usampler2D clTiles;
#endif

// lo = 0: every fragment in front of the far plane finds its cluster (near-plane rounding included).
ClTile clPlainTile() { return ClTile(0.0, 3.0e38, 0, clFineSlices() - 1, CL_REFINE_BITS, clGrid.z, false); }

ClTile clDecodeTile(uvec4 v) {
  return ClTile(uintBitsToFloat(v.x), uintBitsToFloat(v.y), int(v.z & 0xFFFu), int((v.z >> 12) & 0xFFFu), int((v.z >> 24) & 0x3Fu), int(v.w), (v.z & 0x40000000u) != 0u);
}

ClTile clTileOf(ivec2 t) {
#if CL_DEPTH_CULLING
  return clDecodeTile(texelFetch(clTiles, t, 0));
#else
  return clPlainTile();
#endif
}

// Cluster j of a tile: its fine slices (x, y) and view depths (z, w; w < 0: open), clipped to
// the depths the tile's lists serve.
vec4 clClusterSlices(ClTile ti, int j) {
  int c = (ti.s0 >> ti.m) + j;
  int f0 = max(ti.s0, c << ti.m), f1 = min(ti.s1, ((c + 1) << ti.m) - 1);
  float d0 = max(ti.lo, clFineDepthRange(f0).x);
  float e = clFineDepthRange(f1).y;
  float d1 = ti.hi < 3.0e38 ? (e < 0.0 ? ti.hi : min(ti.hi, e)) : e;
  return vec4(float(f0), float(f1), d0, d1);
}

// The cluster of a tile that serves view depth d in fine slice f, or -1: d lies in front of the
// tile's lists (a surface the depth did not see, e.g. a transparent one in front of the opaque
// one), which the forward shader then shades by walking the masks instead (exact).
// Beyond the tile's farthest depth (hi, margins included), in a tile whose every pixel shows
// geometry, a fragment is hidden: it lies behind the opaque surface that the depth shows at its
// own pixel, which the application's pass draws with depth testing and which replaces it. (Where
// a pixel of the tile shows no geometry, e.g. sky behind a glass pane, a fragment beyond hi may
// be visible: it walks the masks.) Such fragments (overdraw: 38 % of the plaza's
// fragments, 7-18 % of them beyond hi) take the tile's last list, not the mask walk, which made
// the forward pass 1.3-1.5x slower in SwiftShader. The contract: the depth must come from
// opaque geometry that the shading pass draws too (docs/guide.md).
// Just beyond hi, within a slack of 2^-12 of the depth and of the view's distance from the
// origin (float32 positions far from the origin rebuild depths metres off: at 1e6 without
// setOrigin, visible fragments landed beyond hi), a fragment still walks the masks.
int clClusterSlot(ClTile ti, float d, int f) {
  if (ti.n == 0 || !(d >= ti.lo)) return -1;
  if (d > ti.hi) return ti.covered && d > ti.hi + (ti.hi + length(clView[3].xyz)) * 0.000244140625 ? ti.n - 1 : -1;
  return (f >> ti.m) - (ti.s0 >> ti.m);
}
