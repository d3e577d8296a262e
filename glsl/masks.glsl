// Cluster masks: bit i of a mask word says "light i may touch this tile / slice".
// A mask texel holds 4 channels of CL_BITS bits (RGBA8: 8 bits as k/255; RGBA32F: 24 exact
// integer bits), so CL_BITS_PER_TEXEL = 4 * CL_BITS lights share a texel. Word w of every tile
// lives in block w of an atlas (blocks of tilesX x tilesY texels, clMaskLayout.x blocks per
// row); slice masks likewise with blocks of slices x 1. Occupancy: bit j of group g is set when
// word 32g + j is non-zero, so loops skip empty words.
uniform highp sampler2D clTileMask;
uniform highp sampler2D clSliceMask;
uniform highp usampler2D clTileOcc;
uniform highp usampler2D clSliceOcc;
uniform ivec4 clMaskLayout; // blocks per row: tile mask, slice mask, tile occupancy, slice occupancy

#define CL_BITS_PER_TEXEL (4 * CL_BITS)

ivec2 clAtlasTexel(int block, int perRow, ivec2 blockSize, ivec2 local) {
  return ivec2(block % perRow, block / perRow) * blockSize + local;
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
uvec4 clSliceWord(int s, int w) {
  return clDecodeMask(texelFetch(clSliceMask, clAtlasTexel(w, clMaskLayout.y, ivec2(clGrid.z, 1), ivec2(s, 0)), 0));
}

// Which words of group g can hold lights of cluster (t, s).
uint clGroupWords(ivec2 t, int s, int g) {
#if CL_OCCUPANCY
  return texelFetch(clTileOcc, clAtlasTexel(g, clMaskLayout.z, clGrid.xy, t), 0).r &
         texelFetch(clSliceOcc, clAtlasTexel(g, clMaskLayout.w, ivec2(clGrid.z, 1), ivec2(s, 0)), 0).r;
#else
  int n = clCounts.y - 32 * g;
  return n >= 32 ? 0xFFFFFFFFu : (1u << uint(n)) - 1u;
#endif
}
