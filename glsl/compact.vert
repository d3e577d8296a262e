#version 300 es
// Pass compact, geometry: one quad per tile over the tile's record slots 0..n-1 (records.glsl:
// ceil(n / 2) columns, two rows), n the tile's clusters (tiles.glsl), all tiles in one
// non-instanced draw of six vertices each.
// A tile without clusters, or without a light, draws nothing: compaction runs one fragment per
// cluster that can hold a light, and costs nothing elsewhere.
#include "common"
#include "grid"
#include "masks"
#include "tiles"
#include "records"
#include "maskQuad"

uniform vec2 clTarget; // records texture size in texels

flat out ivec2 vTile;
flat out int vTileIndex;

void main() {
  int t = gl_VertexID / 6;
  ivec2 tile = ivec2(t % clGrid.x, t / clGrid.x);
  vTile = tile;
  vTileIndex = t;
  ClTile ti = clTileOf(tile);
  int n = clTileHasLights(tile) ? ti.n : 0;
  if (n == 0) { gl_Position = vec4(-2.0, -2.0, 0.0, 1.0); return; } // zero-area, clipped
  vec2 at = vec2(clRecordTexel(t, 0));
  gl_Position = clQuadVertex(gl_VertexID % 6, at, at + vec2(float((n + 1) >> 1), 2.0), clTarget);
}
