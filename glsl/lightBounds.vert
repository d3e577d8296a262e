#version 300 es
// Pass lightBounds: one vertex per light, transform feedback, rasterizer discard.
// Output: the bounds record of boundsRecord.glsl, one varying per texel in BOUNDS_RECORD order.
#include "common"
#include "grid"
#include "lights"
#include "bounds"


out vec4 bSphere;
out vec4 bRect;
out vec4 bSlices;
out vec4 bApex;
out vec4 bAxis;

bool clFinite(vec4 v) { return all(lessThan(abs(v), vec4(3.0e38))); }

void main() {
  gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
  gl_PointSize = 1.0;
  ClLight L = clFetchLight(gl_VertexID);
  vec3 apex = (clView * vec4(L.position, 1.0)).xyz;
  bool spot = clIsSpot(L.cosOuter);
  vec3 axis = spot ? normalize(mat3(clView) * L.direction) : vec3(0.0, 0.0, -1.0);
  float cosO = spot ? L.cosOuter : -2.0;
  float sinO = spot ? sqrt(max(0.0, 1.0 - cosO * cosO)) : 0.0;
  vec3 c = apex;
  float r = L.range;
  if (spot) {
    vec2 o = clSpotSphere(L.range, cosO, sinO);
    c = apex + axis * o.x;
    r = o.y;
  }
  r = clInflate(r, c);
  bApex = vec4(apex, L.range);
  bAxis = vec4(axis, 0.0);
  bSlices = vec4(0.0, -1.0, cosO, sinO);
  bRect = vec4(0.0, 0.0, -1.0, -1.0);
  bSphere = vec4(c, -1.0);
  // Only GPU-written lights can carry NaN/Inf here (CPU lights are checked on entry).
  if (!(r > 0.0) || !clFinite(vec4(c, r))) return;

  float d = -c.z;
  vec2 bx, by;
  if (!clAxisSlopeBounds(c.x, d, r, clScreen.z, bx) || !clAxisSlopeBounds(c.y, d, r, clScreen.z, by)) return;
  float x0 = clPixelX(bx.x), x1 = clPixelX(bx.y), y0 = clPixelY(by.x), y1 = clPixelY(by.y);
  x0 -= clPixelMargin(x0); x1 += clPixelMargin(x1);
  y0 -= clPixelMargin(y0); y1 += clPixelMargin(y1);
  if (x1 < 0.0 || x0 > clScreen.x || y1 < 0.0 || y0 > clScreen.y) return;
  // Light level of detail (off when clCounts.w == 0): a light whose whole volume covers fewer
  // than clCounts.w pixels across is skipped; its few pixels lose its light (the declared error).
  if (clCounts.w > 0 && max(x1 - x0, y1 - y0) < float(clCounts.w)) return;
  float T = float(clGrid.w);
  vec2 tmax = vec2(clGrid.xy - 1);
  bRect = vec4(clamp(floor(vec2(x0, y0) / T), vec2(0.0), tmax), clamp(floor(vec2(x1, y1) / T), vec2(0.0), tmax));
  bSlices.xy = vec2(float(clFineSliceOfDepth(max(d - r, clScreen.z))), float(clFineSliceOfDepth(d + r))); // fine slices
  bSphere.w = r;
}
