// The per-light bounds record written by the lightBounds pass (transform feedback) and copied
// into an RGBA32F texture, CL_BOUNDS_PER_ROW lights per row, 5 texels per light:
//   0: sphere  view-space centre, inflated radius (< 0: the light is invisible this frame)
//   1: rect    tile x0, y0, x1, y1 (inclusive)
//   2: slices  s0, s1, cosOuter (< -1.5 for point lights), sinOuter
//   3: apex    view-space light position, range
//   4: axis    view-space spot direction, 0
uniform highp sampler2D clBounds;

vec4 clBoundsTexel(int i, int k) {
  return texelFetch(clBounds, ivec2((i % CL_BOUNDS_PER_ROW) * 5 + k, i / CL_BOUNDS_PER_ROW), 0);
}
