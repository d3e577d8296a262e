// The coarser levels of the slice masks (masks.glsl), for the programs that walk clusters of
// runs of fine slices (the compaction pass). Not part of the forward chunk: it walks fine slices.
uniform highp sampler2D clSliceLevels;

// Word w of run c at level m (level 0: fine slice c).
uvec4 clSliceWord(int m, int c, int w) {
  return m == 0 ? clFineSliceWord(c, w) : clDecodeMask(texelFetch(clSliceLevels, clSliceTexel(m, c, w), 0));
}
