// Light bounds in float32: src/bounds.js line by line, plus margins that make every result a
// superset of the float64 reference (so the GPU never misses a light the reference keeps).
//  - radii grow by 1/1024 relative plus 2^-18 of the distance to the eye: float32 positions
//    are off by a few ulps of their magnitude, and the tangent construction needs |c| - r not to
//    vanish in rounding when the eye is near the sphere's surface;
//  - pixel bounds grow by 1/64 px plus 2^-16 relative.
const float CL_R_REL = 1.0 / 1024.0;
const float CL_R_ABS = 1.0 / 262144.0;

float clInflate(float r, vec3 c) { return r * (1.0 + CL_R_REL) + length(c) * CL_R_ABS; }

// Bounding sphere of a spot (offset along the axis, radius); see src/bounds.js spotSphere.
vec2 clSpotSphere(float range, float cosO, float sinO) {
  if (cosO >= 0.70710678) { float r = range / (2.0 * cosO); return vec2(r, r); }
  return vec2(range * cosO, range * sinO);
}

// Extreme slopes u/d of the disk (u, d, r) cut at depth >= n. false: nothing in front.
bool clAxisSlopeBounds(float u, float d, float r, float n, out vec2 b) {
  b = vec2(0.0);
  if (d + r < n) return false;
  float dist2 = u * u + d * d, r2 = r * r;
  float e = n - d;
  float h = d - r < n ? sqrt(max(0.0, r2 - e * e)) : 0.0;
  if (dist2 <= r2) { b = vec2(u - h, u + h) / n; return true; }
  float dist = sqrt(dist2);
  float t = sqrt(max(0.0, (dist - r) * (dist + r)));
  float tt = t * t, tr = t * r;
  float hiU = (tt * u + tr * d) / dist2, hiD = (tt * d - tr * u) / dist2;
  float loU = (tt * u - tr * d) / dist2, loD = (tt * d + tr * u) / dist2;
  b.y = hiD >= n ? hiU / hiD : (u + h) / n;
  b.x = loD >= n ? loU / loD : (u - h) / n;
  return true;
}

float clPixelMargin(float p) { return 1.0 / 64.0 + abs(p) * (1.0 / 65536.0); }
