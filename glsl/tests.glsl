// Per-tile and per-cluster light tests (src/bounds.js tests 2 and 4), conservative in float32.
// A light here is its bounds record: sphere = (view centre, inflated radius),
// cone = (cosOuter, sinOuter) with cosOuter below CL_SPOT_TEST for point lights,
// apex = (view pos, range), axis = view direction.
#include "grid"
#include "lights"
#include "bounds"

const float CL_COS_EPS = 1.0 / 262144.0;
const float CL_D_REL = 1.0 / 65536.0;

// Test 2: sphere vs the bounding cone of tile t's pyramid. sinA comes from a cross product so
// that tiny tiles (narrow fields of view) keep a non-zero cone.
bool clSphereMeetsTileCone(ivec2 t, vec4 sph) {
  vec4 s = clTileSlopes(t);
  vec3 ax = normalize(vec3(0.5 * (s.x + s.y), 0.5 * (s.z + s.w), -1.0));
  vec3 c0 = normalize(vec3(s.x, s.z, -1.0)), c1 = normalize(vec3(s.y, s.z, -1.0));
  vec3 c2 = normalize(vec3(s.x, s.w, -1.0)), c3 = normalize(vec3(s.y, s.w, -1.0));
  float cosA = min(min(dot(ax, c0), dot(ax, c1)), min(dot(ax, c2), dot(ax, c3)));
  float sinA = max(max(length(cross(ax, c0)), length(cross(ax, c1))), max(length(cross(ax, c2)), length(cross(ax, c3))));
  float dist = length(sph.xyz);
  if (dist <= sph.w) return true;
  float sinB = sph.w / dist, cosB = sqrt(max(0.0, 1.0 - sinB * sinB));
  float cosC = dot(ax, sph.xyz) / dist;
  return cosC >= cosA * cosB - sinA * sinB - CL_COS_EPS;
}

// Test 4: the light against the box of cluster (tile t, slice sl) clipped to the sphere's
// depth range; spots also against the sphere around that box (Wronski 2016). In two parts, so
// that the caller fetches a light's cone only when its sphere meets the box.
// slopes = clTileSlopes(t), depths = the cluster's view depths (tiles.glsl clClusterSlices), hoisted by the caller.

// The cluster's depths clipped to the sphere's, [a, b] (a > b: they miss), with the margins
// CL_D_REL of float32 depths.
vec2 clSphereDepthsInCluster(vec2 depths, vec4 sph) {
  float dc = -sph.z;
  return vec2(max(depths.x * (1.0 - CL_D_REL), dc - sph.w), depths.y < 0.0 ? dc + sph.w : min(depths.y * (1.0 + CL_D_REL), dc + sph.w));
}

bool clSphereMeetsCluster(vec4 slopes, vec2 depths, vec4 sph, out vec3 lo, out vec3 hi) {
  vec2 ab = clSphereDepthsInCluster(depths, sph);
  float a = ab.x, b = ab.y;
  lo = vec3(min(slopes.x * a, slopes.x * b), min(slopes.z * a, slopes.z * b), -b);
  hi = vec3(max(slopes.y * a, slopes.y * b), max(slopes.w * a, slopes.w * b), -a);
  if (a > b) return false;
  vec3 e = max(max(lo - sph.xyz, vec3(0.0)), sph.xyz - hi);
  return dot(e, e) <= sph.w * sph.w;
}

// How far a fragment whose float32 projection puts it inside a tile (or one of its parts) may lie
// outside the exact pyramid: (r + |c|) 2^-14 for a point of sphere sph (one beyond a cut's plane
// by e in slope lies some e d from it, and d < r + |c| for a point the sphere holds).
float clCutMargin(vec4 sph) { return (sph.w + length(sph.xyz)) * (1.0 / 16384.0); }

// The view depths of sphere sph inside the pyramid of a tile with slopes `slopes`: its depths
// dc +- h, narrowed by the pyramid's least distance from the centre (src/reference/bounds.js
// sphereDepthsInTile, line by line, says why it is conservative).
vec2 clSphereDepthsInTile(vec4 slopes, vec4 sph) {
  float dc = -sph.z, a = dc - sph.w, b = dc + sph.w;
  float gx = max(0.0, max(min(slopes.x * a, slopes.x * b) - sph.x, sph.x - max(slopes.y * a, slopes.y * b)));
  float gy = max(0.0, max(min(slopes.z * a, slopes.z * b) - sph.y, sph.y - max(slopes.w * a, slopes.w * b)));
  float g = max(0.0, sqrt(gx * gx + gy * gy) - clCutMargin(sph));
  float h = sqrt(max(0.0, sph.w * sph.w - g * g));
  return vec2(dc - h, dc + h);
}

// A tile cut into CL_TILE_PARTS (3) x CL_TILE_PARTS parts (records.glsl): the slopes of the cuts
// in x and y, edges included (cut k at the pixel k / 3 of the way across the tile, as in
// grid.glsl clPartOfPixel; the edges are the tile's, slopes = clTileSlopes): column k spans
// x[k] .. x[k + 1].
#if CL_TILE_PARTS != 3
#error clTileParts and clPartBoxes cut a tile into 3 x 3 parts (four cuts a side, one vec4)
#endif
struct ClParts { vec4 x; vec4 y; };

ClParts clTileParts(ivec2 t, vec4 slopes) {
  vec4 b = clTilePixels(t);
  vec2 p1 = b.xy + (b.zw - b.xy) * (1.0 / 3.0), p2 = b.xy + (b.zw - b.xy) * (2.0 / 3.0);
  return ClParts(vec4(slopes.x, clSlopeX(p1.x), clSlopeX(p2.x), slopes.y), vec4(slopes.z, clSlopeY(p1.y), clSlopeY(p2.y), slopes.w));
}

// The boxes of a tile's parts between view depths ab (clSphereDepthsInCluster): column k spans
// x0[k] .. x1[k] in view x, row k y0[k] .. y1[k] in view y, all of them -ab.y .. -ab.x in z.
// Computed once for a light's sphere and cone masks.
struct ClPartBoxes { vec3 x0; vec3 x1; vec3 y0; vec3 y1; };

ClPartBoxes clPartBoxes(ClParts q, vec2 ab) {
  vec4 xa = q.x * ab.x, xb = q.x * ab.y, ya = q.y * ab.x, yb = q.y * ab.y;
  return ClPartBoxes(min(xa.xyz, xb.xyz), max(xa.yzw, xb.yzw), min(ya.xyz, yb.xyz), max(ya.yzw, yb.yzw));
}

// The parts of a tile (bit x + 3 y) whose boxes p between view depths ab sphere sph meets
// (src/reference/bounds.js lightPartMask): test 4 for each part, with the radius widened by
// clCutMargin, since a fragment's float32 projection may put it a rounding error across a cut.
uint clSpherePartMask(ClPartBoxes p, vec4 sph, vec2 ab) {
  float r = sph.w + clCutMargin(sph);
  float ez = max(0.0, max(-ab.y - sph.z, sph.z + ab.x));
  vec3 gx = max(vec3(0.0), max(p.x0 - sph.x, sph.x - p.x1));
  vec3 gy = max(vec3(0.0), max(p.y0 - sph.y, sph.y - p.y1));
  vec3 room = vec3(r * r - ez * ez) - gx * gx; // what each column leaves for the row's distance
  gy *= gy;
  uint m = 0u;
  for (int y = 0; y < 3; y++) {
    bvec3 in3 = lessThanEqual(vec3(gy[y]), room);
    m |= (uint(in3.x) | uint(in3.y) << 1 | uint(in3.z) << 2) << (3 * y);
  }
  return m;
}

// The spot part of test 4: the cone against the sphere around the clipped box [lo, hi].
bool clConeMeetsBox(vec3 lo, vec3 hi, vec2 cone, vec4 apex, vec3 axis) {
  vec3 m = 0.5 * (lo + hi) - apex.xyz;
  float rho = 0.5 * length(hi - lo) * (1.0 + CL_R_REL) + length(apex.xyz) * CL_R_ABS;
  float v1 = dot(m, axis);
  float closest = cone.x * sqrt(max(0.0, dot(m, m) - v1 * v1)) - v1 * cone.y;
  float range = apex.w * (1.0 + CL_R_REL);
  return !(closest > rho || v1 > rho + range || v1 < -rho);
}

// A spot's parts: those of mask m (clSpherePartMask) whose boxes p between depths ab its cone meets
// too (clConeMeetsBox for each part's box, grown by margin w = clCutMargin in x and y, as the
// sphere's radius is). Spots are 40 % of the random box scenes' lights, and the sphere around a
// wide cone covers parts the cone never lights. clConeMeetsBox is written out here for the three
// boxes of a row at once (vec3 lanes): a loop over nine parts, indexing the cut vectors by its
// counter, cost compaction 3-5 ms more of 11-13 at 2,048 box-scene lights in SwiftShader.
bvec3 clConeMeetsRow(vec3 x0, vec3 x1, vec2 y, vec2 z, vec2 cone, vec4 apex, vec3 axis) {
  vec3 mx = 0.5 * (x0 + x1) - apex.x, ex = x1 - x0;
  float my = 0.5 * (y.x + y.y) - apex.y, mz = 0.5 * (z.x + z.y) - apex.z, ey = y.y - y.x, ez = z.y - z.x;
  vec3 rho = 0.5 * sqrt(ex * ex + (ey * ey + ez * ez)) * (1.0 + CL_R_REL) + length(apex.xyz) * CL_R_ABS;
  vec3 v1 = mx * axis.x + (my * axis.y + mz * axis.z);
  vec3 closest = cone.x * sqrt(max(vec3(0.0), mx * mx + (my * my + mz * mz) - v1 * v1)) - v1 * cone.y;
  float range = apex.w * (1.0 + CL_R_REL);
  return not(bvec3(uvec3(greaterThan(closest, rho)) | uvec3(greaterThan(v1, rho + range)) | uvec3(lessThan(v1, -rho))));
}

uint clConePartMask(uint m, ClPartBoxes p, vec2 ab, float w, vec2 cone, vec4 apex, vec3 axis) {
  vec3 x0 = p.x0 - w, x1 = p.x1 + w, y0 = p.y0 - w, y1 = p.y1 + w;
  vec2 z = vec2(-ab.y, -ab.x);
  bvec3 r0 = clConeMeetsRow(x0, x1, vec2(y0.x, y1.x), z, cone, apex, axis);
  bvec3 r1 = clConeMeetsRow(x0, x1, vec2(y0.y, y1.y), z, cone, apex, axis);
  bvec3 r2 = clConeMeetsRow(x0, x1, vec2(y0.z, y1.z), z, cone, apex, axis);
  uvec3 c = uvec3(r0) | uvec3(r1) << 3u | uvec3(r2) << 6u;
  return m & ((c.x | c.y << 1u | c.z << 2u));
}
