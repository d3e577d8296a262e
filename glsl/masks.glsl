// Cluster masks: bit i of a mask word says "light i may touch this tile / slice".
// A mask texel holds 4 channels of CL_BITS bits (RGBA8: 8 bits as k/255; RGBA32F: 24 exact
// integer bits), so CL_BITS_PER_TEXEL = 4 * CL_BITS lights share a texel. Word w of every tile
// lives in block w of an atlas (blocks of tilesX x tilesY texels, clMaskLayout.x blocks per
// row). Slice masks likewise, with blocks of CL_SLICE_BLOCK x 1 texels: the word's fine slices
// (level 0), then pairs of them (level 1), then quadruples, the slices (level 2), side by side;
// level m says "light i may touch an aligned run of 2^m fine slices" (tiles.glsl clusters are such
// runs). Level 0 lives in clSliceMask (the lightRaster pass draws it), levels 1 and 2 in another
// texture (the sliceLevels pass ORs them from level 0; levels.glsl reads them), each at its place
// in the block.
// Occupancy: bit j of group g is set when word 32g + j is non-zero, so loops skip empty words;
// the slice occupancy covers every level. A frame whose lights fill few words has none (the
// occupancy pass does not run, passes/occupancy.js OCCUPANCY_MIN_WORDS; clMaskLayout.z is 0):
// its loops take every active word.
uniform highp sampler2D clTileMask;
uniform highp sampler2D clSliceMask;
uniform highp usampler2D clTileOcc;
uniform highp usampler2D clSliceOcc;
uniform ivec4 clMaskLayout; // blocks per row: tile mask, slice mask, tile occupancy, slice occupancy

#define CL_BITS_PER_TEXEL (4 * CL_BITS)
// A slice-mask block: levels 0..CL_LEVELS-1 of widths F, F/2, F/4 for F = CL_REFINE * slices.
#define CL_SLICE_BLOCK (clGrid.z * (2 * CL_REFINE - 1))

// Where level m starts in a slice-mask block: F (2 - 2^(1-m)).
int clSliceLevelOffset(int m) { return clGrid.z * (2 * CL_REFINE - ((2 * CL_REFINE) >> m)); }

ivec2 clAtlasTexel(int block, int perRow, ivec2 blockSize, ivec2 local) {
  return clDivMod(block, perRow).yx * blockSize + local;
}

uvec4 clDecodeMask(vec4 v) {
#if CL_MASK_FLOAT
  return uvec4(v);
#else
  return uvec4(v * 255.0 + 0.5);
#endif
}

uvec4 clTileWord(ivec2 t, int w) {
  return clDecodeMask(texelFetch(clTileMask, clAtlasTexel(w, clMaskLayout.x, clGrid.xy, t), 0));
}
// Where word w of run c at level m lives in the slice-mask atlas (level 0: fine slice c).
ivec2 clSliceTexel(int m, int c, int w) {
  return clAtlasTexel(w, clMaskLayout.y, ivec2(CL_SLICE_BLOCK, 1), ivec2(clSliceLevelOffset(m) + c, 0));
}

// Word w of fine slice f.
uvec4 clFineSliceWord(int f, int w) { return clDecodeMask(texelFetch(clSliceMask, clSliceTexel(0, f, w), 0)); }

vec4 clEncodeMask(uvec4 v) {
#if CL_MASK_FLOAT
  return vec4(v);
#else
  return vec4(v) / 255.0;
#endif
}

// Which words of group g can hold lights of tile t and run c at level m.
uint clGroupWords(ivec2 t, int m, int c, int g) {
#if CL_OCCUPANCY
  if (clMaskLayout.z > 0) {
    return texelFetch(clTileOcc, clAtlasTexel(g, clMaskLayout.z, clGrid.xy, t), 0).r &
           texelFetch(clSliceOcc, clAtlasTexel(g, clMaskLayout.w, ivec2(CL_SLICE_BLOCK, 1), ivec2(clSliceLevelOffset(m) + c, 0)), 0).r;
  }
#endif
  int n = clCounts.y - 32 * g;
  return n >= 32 ? 0xFFFFFFFFu : (1u << uint(n)) - 1u;
}

// Does tile t hold any light? (Without occupancy: assume so.)
bool clTileHasLights(ivec2 t) {
#if CL_OCCUPANCY
  if (clMaskLayout.z == 0) return true;
  for (int g = 0; g < clCounts.z; g++) if (texelFetch(clTileOcc, clAtlasTexel(g, clMaskLayout.z, clGrid.xy, t), 0).r != 0u) return true;
  return false;
#else
  return true;
#endif
}
