#version 300 es
// Pass compact, geometry: one quad per tile over the tile's record slots 0..n-1 (records.glsl:
// ceil(n / 2) columns, two rows), n the tile's clusters (tiles.glsl), all tiles in one
// non-instanced draw of six vertices each.
// A tile without clusters, or without a light, draws nothing: compaction runs one fragment per
// cluster that can hold a light, and costs nothing elsewhere; nor does a later pass of a chain
// where the tile has nothing left.
#include "common"
#include "grid"
#include "masks"
#include "tiles"
#include "records"
#include "maskQuad"

uniform vec2 clTarget; // records texture size in texels
uniform int clPass;        // the pass of a chain (compact.frag)
uniform int clPassLayers;
uniform highp usampler2D clState; // a chain's state after the pass before: (entries found, last light written)

flat out ivec2 vTile;
flat out int vTileIndex;

void main() {
  int t = gl_VertexID / 6;
  ivec2 tile = ivec2(t % clGrid.x, t / clGrid.x);
  vTile = tile;
  vTileIndex = t;
  ClTile ti = clTileOf(tile);
  int n = clTileHasLights(tile) ? ti.n : 0;
  // A later pass of a chain draws only the tiles with a cluster whose part before was full: the
  // others have nothing left to walk (their state, not rewritten, keeps the count: compactCount.frag).
  if (clPass > 0 && n > 0) {
    int kLo = clPartStart(clPass, clPassLayers);
    bool more = false;
    for (int j = 0; j < n && !more; j++) more = int(texelFetch(clState, clRecordTexel(t, j), 0).x) >= kLo;
    if (!more) n = 0;
  }
  if (n == 0) { gl_Position = vec4(-2.0, -2.0, 0.0, 1.0); return; } // zero-area, clipped
  vec2 at = vec2(clRecordTexel(t, 0));
  gl_Position = clQuadVertex(gl_VertexID % 6, at, at + vec2(float((n + 1) >> 1), 2.0), clTarget);
}
