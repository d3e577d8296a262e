// What each tile's lists serve (src/reference/grid.js tileClusters): the view depths [lo, hi],
// their fine slices [s0, s1], the level m (clusters are aligned runs of 2^m fine slices) and the
// number of clusters n. Without depth-aware culling every tile is the plain tile: all depths,
// cluster j = slice j. With it the depthBounds pass writes one RGBA32UI texel per tile:
//   x, y: float bits of lo and hi (hi = 3e38: unbounded), z: s0 | s1 << 12 | m << 24 | covered << 30, w: n.
// covered: every pixel of the tile shows geometry in the depth (none is at the cleared value).
struct ClTile { float lo; float hi; int s0; int s1; int m; int n; bool covered; };

#if CL_DEPTH_CULLING
uniform highp usampler2D clTiles;
// The scene's depth: the application's depth texture in the depthBounds pass; in the forward
// chunk the same texture where update() was told it may be read while shading (the depth's
// skipHidden, clHidden below), else a 1x1 placeholder (sampling a texture attached to the
// framebuffer being drawn is a feedback loop, an error in WebGL).
uniform highp sampler2D clDepth;
#endif
// The depth of this frame (src/frame.js): the value it was cleared to, 1 if it holds z_ndc
// (clip control [0, 1]), half a step of its precision (at least 2^-21: 8 float32 ulps at 1),
// and 1 if the forward chunk may skip the fragments it hides (clHidden).
uniform vec4 clDepthParams;

// View depth of a depth-buffer value: z_ndc = (P22 z + P23) / -z  =>  d = P23 / (z_ndc + P22),
// with P22, P23 of the projection in clProjZ.xy (grid.glsl). Values that map behind the eye or
// to infinity count as infinitely far.
float clViewDepthOf(float depth) {
  float z = clDepthParams.y > 0.5 ? depth : 2.0 * depth - 1.0;
  float d = clProjZ.y / (z + clProjZ.x);
  return d > 0.0 && d < 3.0e38 ? d : 3.0e38;
}

// The view depths [a, b] a depth-buffer value stands for: half a step of its precision each way.
vec2 clViewDepthsOf(float z) {
  float a = clViewDepthOf(clamp(z - clDepthParams.z, 0.0, 1.0)), b = clViewDepthOf(clamp(z + clDepthParams.z, 0.0, 1.0));
  return vec2(min(a, b), max(a, b));
}

// The farther of clViewDepthsOf(z): the depth-buffer value half a step towards the far side
// (clProjZ.w: +1 where larger values lie farther, p23 < 0; -1 for reversed depth). The view
// depth is monotonic in the value over [0, 1], and the near side never maps to 3e38, so this is
// max(a, b) with one division instead of two (the forward chunk's clHidden).
float clViewDepthFar(float z) { return clViewDepthOf(clamp(z + clProjZ.w * clDepthParams.z, 0.0, 1.0)); }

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

// Is view depth d beyond depth hi (a surface's), with a slack of 2^-12 of the depth and of the
// view's distance from the origin? Float32 positions far from the origin rebuild depths metres
// off (at 1e6 without setOrigin, visible fragments landed beyond the depth they show).
// (clProjZ.z: that distance, |clView[3].xyz|, computed once per frame by src/frame.js.)
bool clBeyond(float d, float hi) { return d > hi + (hi + clProjZ.z) * 0.000244140625; }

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
// Just beyond hi, within the slack of clBeyond, a fragment still walks the masks.
int clClusterSlot(ClTile ti, float d, int f) {
  if (ti.n == 0 || !(d >= ti.lo)) return -1;
  if (d > ti.hi) return ti.covered && clBeyond(d, ti.hi) ? ti.n - 1 : -1;
  return (f >> ti.m) - (ti.s0 >> ti.m);
}

// Is a fragment at view depth d, shaded at pixel fragCoord, hidden by the opaque surface the
// depth shows at that pixel? It lies beyond that surface's depths (clBeyond), so the
// application's pass, which draws that surface with depth testing, never shows it: it is drawn
// over, or fails the depth test. The forward chunk then shades it with no light at all (the
// plaza's overdraw: 38 % of its fragments; the forward pass 1.4x-1.75x faster at 4,096-16,384
// lights, docs/benchmark.md). Only where update() said the depth may be read while shading
// (clDepthParams.w); never at a pixel without geometry.
bool clHidden(vec2 fragCoord, float d) {
#if CL_DEPTH_CULLING
  if (clDepthParams.w == 0.0) return false;
  float z = texelFetch(clDepth, ivec2(min(fragCoord, clScreen.xy - 0.5)), 0).r;
  return z != clDepthParams.x && clBeyond(d, clViewDepthFar(z));
#else
  return false;
#endif
}
