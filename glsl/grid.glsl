// The cluster grid in float32: the formulas of src/reference/grid.js (the float64 reference), in
// step. The uniforms are the frame's (glsl/frameUniforms.js).
uniform ivec4 clGrid;    // tilesX, tilesY, slices (clusters per tile), tileSize (pixels)
uniform vec4 clScreen;   // width, height (pixels), near, far
uniform vec4 clSlicing;  // sliceNear, sliceScale = (F-1)/log2(far/sliceNear) for F fine slices, log2(sliceNear), far
uniform vec4 clProj;     // p00, p11, p02, p12 (x_ndc = p00 * x/d - p02, d = -z_view)
uniform vec4 clProjZ;    // p22, p23 (z_ndc = (p22 z_view + p23) / d; all of the projection divided by -m[11]), |clView[3].xyz|, p23 < 0 ? 1 : -1
uniform ivec4 clCounts;  // light count, active mask words, active occupancy groups, LOD pixels (0: off)
uniform mat4 clView;     // world (relative to the light store's origin) to view

// Fine slices: CL_REFINE per slice (src/reference/grid.js).
int clFineSlices() { return CL_REFINE * clGrid.z; }

// Fine slice of view depth d. NaN, d < sliceNear -> 0; beyond far -> the last fine slice.
int clFineSliceOfDepth(float d) {
  if (!(d >= clSlicing.x) || clSlicing.y == 0.0) return 0;
  float t = floor((log2(d) - clSlicing.z) * clSlicing.y);
  t = t >= 0.0 ? min(t, float(clFineSlices())) : 0.0; // keeps int() defined for Inf
  return min(clFineSlices() - 1, 1 + int(t));
}

// View-depth interval [d0, d1) of fine slice f; d1 < 0 means open (the last fine slice).
vec2 clFineDepthRange(int f) {
  float d0 = f == 0 ? clScreen.z : exp2(clSlicing.z + float(f - 1) / clSlicing.y);
  float d1 = f >= clFineSlices() - 1 ? -1.0 : exp2(clSlicing.z + float(f) / clSlicing.y);
  return vec2(d0, d1);
}

float clSlopeX(float px) { return (2.0 * px / clScreen.x - 1.0 + clProj.z) / clProj.x; }
float clSlopeY(float py) { return (2.0 * py / clScreen.y - 1.0 + clProj.w) / clProj.y; }
float clPixelX(float s) { return (clProj.x * s - clProj.z + 1.0) * 0.5 * clScreen.x; }
float clPixelY(float s) { return (clProj.y * s - clProj.w + 1.0) * 0.5 * clScreen.y; }

// Pixels (x0, y0, x1, y1) bounding tile t; the last column/row ends at the viewport edge.
vec4 clTilePixels(ivec2 t) {
  float T = float(clGrid.w);
  return vec4(vec2(t) * T, min(vec2(t + 1) * T, clScreen.xy));
}

// Slopes (x0, x1, y0, y1) bounding tile t.
vec4 clTileSlopes(ivec2 t) {
  vec4 p = clTilePixels(t);
  return vec4(clSlopeX(p.x), clSlopeX(p.z), clSlopeY(p.y), clSlopeY(p.w));
}

// The column and row of tile t's CL_TILE_PARTS x CL_TILE_PARTS parts (records.glsl) that pixel p
// of the tile lies in (p inside the viewport: clustered.glsl clCellOf clamps it); the cuts lie
// where tests.glsl clTileParts puts them.
uvec2 clPartOfPixel(ivec2 t, vec2 p) {
  vec4 b = clTilePixels(t);
  return uvec2(clamp(floor((p - b.xy) * (float(CL_TILE_PARTS) / (b.zw - b.xy))), 0.0, float(CL_TILE_PARTS - 1)));
}

// Tile of a fragment (gl_FragCoord.xy), clamped into the grid.
ivec2 clTileOfPixel(vec2 p) {
  return clamp(ivec2((floor(p) + 0.5) / float(clGrid.w)), ivec2(0), clGrid.xy - 1); // clDivMod's float division (p >= 0)
}
