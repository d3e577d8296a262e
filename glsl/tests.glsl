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
bool clSphereMeetsCluster(vec4 slopes, vec2 depths, vec4 sph, out vec3 lo, out vec3 hi) {
  float dc = -sph.z;
  float a = max(depths.x * (1.0 - CL_D_REL), dc - sph.w);
  float b = depths.y < 0.0 ? dc + sph.w : min(depths.y * (1.0 + CL_D_REL), dc + sph.w);
  lo = vec3(min(slopes.x * a, slopes.x * b), min(slopes.z * a, slopes.z * b), -b);
  hi = vec3(max(slopes.y * a, slopes.y * b), max(slopes.w * a, slopes.w * b), -a);
  if (a > b) return false;
  vec3 e = max(max(lo - sph.xyz, vec3(0.0)), sph.xyz - hi);
  return dot(e, e) <= sph.w * sph.w;
}

// The view depths of sphere sph inside the pyramid of a tile with slopes `slopes`: its depths
// dc +- h, narrowed by the pyramid's least distance from the centre (src/reference/bounds.js
// sphereDepthsInTile, line by line, says why it is conservative; plaza lights evaluated per
// reaching light 1.99 -> 1.92 at 16 slices).
vec2 clSphereDepthsInTile(vec4 slopes, vec4 sph) {
  float dc = -sph.z, a = dc - sph.w, b = dc + sph.w;
  float gx = max(0.0, max(min(slopes.x * a, slopes.x * b) - sph.x, sph.x - max(slopes.y * a, slopes.y * b)));
  float gy = max(0.0, max(min(slopes.z * a, slopes.z * b) - sph.y, sph.y - max(slopes.w * a, slopes.w * b)));
  float g = max(0.0, sqrt(gx * gx + gy * gy) - (sph.w + length(sph.xyz)) * (1.0 / 16384.0));
  float h = sqrt(max(0.0, sph.w * sph.w - g * g));
  return vec2(dc - h, dc + h);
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
