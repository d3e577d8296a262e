// Light-vs-grid geometry in float64: the reference that glsl/bounds.glsl and glsl/tests.glsl
// follow line by line (the GPU adds small conservative margins, see there).
//
// A light belongs to cluster C = (tx, ty, j) iff all four hold:
//   1. rect:   tile (tx, ty) lies in the light's projected-sphere tile rectangle (exact bounds,
//              Mara & McGuire 2013, clipped at the near plane);
//   2. cone:   its bounding sphere meets the bounding cone of tile (tx, ty)'s pyramid;
//   3. slice:  C's fine slices (grid.js clusterSlices) meet its fine-slice range (the sphere's
//              depth range clipped at near);
//   4. box:    its bounding sphere meets the view-space box of C (the tile's pyramid between
//              C's depths), clipped to the sphere's depth range; for spots also the cone meets
//              the sphere around that box (Wronski 2016). Each test is conservative, so no
//              light that reaches a point of C is ever left out.

import { REFINE, fineSliceOfDepth, pixelOfSlopeX, pixelOfSlopeY, tileParts, tileSlopes } from './grid.js';

/**
 * A light in view space, as the culling sees it.
 * @typedef {object} ViewLight
 * @property {number} cx bounding sphere centre x (view space)
 * @property {number} cy
 * @property {number} cz
 * @property {number} r bounding sphere radius
 * @property {boolean} spot
 * @property {number} ax apex (light position) x, spots only
 * @property {number} ay
 * @property {number} az
 * @property {number} range
 * @property {number} dx cone axis x (unit, view space), spots only
 * @property {number} dy
 * @property {number} dz
 * @property {number} cosOuter
 * @property {number} sinOuter
 */

/**
 * The view depths [a, b] of a sphere (centre c, radius r) inside the pyramid of a tile with
 * slopes [sx0, sx1, sy0, sy1]: the sphere's depth range dc +- h narrowed by how far the pyramid
 * stays from the centre. Over the sphere's depths the pyramid is at least gx from the centre in
 * x and gy in y (each gap is the largest of 0 and two terms linear in the depth, so its smallest
 * value there is bounded below by the linear terms' ends), so a point of both satisfies
 * (d - dc)^2 <= r^2 - gx^2 - gy^2. The gap is shrunk by (r + |c|) 2^-14 first: a fragment whose
 * float32 projection puts it in the tile may lie a rounding error outside the exact pyramid.
 * Record entries carry the depth steps of this range (glsl/tests.glsl clSphereDepthsInTile follows it line by line).
 * @param {[number, number, number, number]} s @param {number} cx @param {number} cy @param {number} cz @param {number} r
 * @returns {[number, number]}
 */
export function sphereDepthsInTile(s, cx, cy, cz, r) {
  const dc = -cz, a = dc - r, b = dc + r;
  const gx = Math.max(0, Math.min(s[0] * a, s[0] * b) - cx, cx - Math.max(s[1] * a, s[1] * b));
  const gy = Math.max(0, Math.min(s[2] * a, s[2] * b) - cy, cy - Math.max(s[3] * a, s[3] * b));
  const g = Math.max(0, Math.hypot(gx, gy) - (r + Math.hypot(cx, cy, cz)) * 2 ** -14);
  const h = Math.sqrt(Math.max(0, r * r - g * g));
  return [dc - h, dc + h];
}

/**
 * Bounding sphere of a spot light's volume (sphere of `range` cut by a cone of half-angle
 * `outer` <= 90 deg). For outer <= 45 deg the sphere through apex and rim; otherwise the sphere
 * around the rim circle. Returns [offset along axis, radius].
 * @param {number} range @param {number} cosOuter @param {number} sinOuter
 * @returns {[number, number]}
 */
export function spotSphere(range, cosOuter, sinOuter) {
  if (cosOuter >= Math.SQRT1_2) {
    const r = range / (2 * cosOuter);
    return [r, r];
  }
  return [range * cosOuter, range * sinOuter];
}

/**
 * Extreme slopes u/d over the disk (u, d, r) cut at depth d >= n: exact, including the camera
 * inside the disk and disks crossing or behind the near line. null when nothing is in front.
 * @param {number} u lateral centre coordinate @param {number} d centre depth (positive ahead)
 * @param {number} r radius @param {number} n near depth (> 0)
 * @returns {[number, number] | null} [min slope, max slope]
 */
export function axisSlopeBounds(u, d, r, n) {
  if (d + r < n) return null;
  const dist2 = u * u + d * d, r2 = r * r;
  const e = n - d;
  const h = d - r < n ? Math.sqrt(Math.max(0, r2 - e * e)) : 0; // half chord on the near line
  if (dist2 <= r2) return [(u - h) / n, (u + h) / n]; // eye inside: only the chord bounds it
  // Tangent points from the eye: T = (t^2 p +- t r p_perp) / |p|^2, p = (u, d), p_perp = (-d, u).
  const t = Math.sqrt(dist2 - r2);
  const tt = t * t, tr = t * r;
  const hiU = (tt * u + tr * d) / dist2, hiD = (tt * d - tr * u) / dist2; // smaller angle: max slope
  const loU = (tt * u - tr * d) / dist2, loD = (tt * d + tr * u) / dist2;
  const hi = hiD >= n ? hiU / hiD : (u + h) / n;
  const lo = loD >= n ? loU / loD : (u - h) / n;
  return [lo, hi];
}

/**
 * Tile rectangle and fine-slice range [f0, f1] of a light (tests 1 and 3), and the slices
 * [s0, s1] around them.
 * @param {import('./grid.js').Grid} g @param {ViewLight} l
 * @returns {{visible: false} | {visible: true, tx0: number, tx1: number, ty0: number, ty1: number, f0: number, f1: number, s0: number, s1: number}}
 */
export function lightBounds(g, l) {
  const d = -l.cz;
  const bx = axisSlopeBounds(l.cx, d, l.r, g.near);
  const by = bx && axisSlopeBounds(l.cy, d, l.r, g.near);
  if (!bx || !by) return { visible: false };
  const x0 = pixelOfSlopeX(g, bx[0]), x1 = pixelOfSlopeX(g, bx[1]);
  const y0 = pixelOfSlopeY(g, by[0]), y1 = pixelOfSlopeY(g, by[1]);
  if (x1 < 0 || x0 > g.width || y1 < 0 || y0 > g.height) return { visible: false };
  if (g.lodPixels > 0 && Math.max(x1 - x0, y1 - y0) < g.lodPixels) return { visible: false }; // light LOD
  const T = g.tileSize;
  /** @param {number} v @param {number} n */
  const clampT = (v, n) => Math.min(n - 1, Math.max(0, Math.floor(v / T)));
  const f0 = fineSliceOfDepth(g, Math.max(d - l.r, g.near)), f1 = fineSliceOfDepth(g, d + l.r);
  return {
    visible: true,
    tx0: clampT(x0, g.tilesX), tx1: clampT(x1, g.tilesX),
    ty0: clampT(y0, g.tilesY), ty1: clampT(y1, g.tilesY),
    f0, f1, s0: Math.floor(f0 / REFINE), s1: Math.floor(f1 / REFINE),
  };
}

/**
 * Bounding cone of a tile's pyramid: axis through the tile centre at depth 1, half-angle to
 * the farthest corner.
 * @param {import('./grid.js').Grid} g @param {number} tx @param {number} ty
 * @returns {{ax: number, ay: number, az: number, cosA: number, sinA: number}}
 */
export function tileCone(g, tx, ty) {
  const [sx0, sx1, sy0, sy1] = tileSlopes(g, tx, ty);
  let ax = (sx0 + sx1) / 2, ay = (sy0 + sy1) / 2, az = -1;
  const al = Math.hypot(ax, ay, az);
  ax /= al; ay /= al; az /= al;
  let cosA = 1;
  for (const [x, y] of [[sx0, sy0], [sx1, sy0], [sx0, sy1], [sx1, sy1]]) {
    cosA = Math.min(cosA, (ax * x + ay * y + az * -1) / Math.hypot(x, y, 1));
  }
  return { ax, ay, az, cosA, sinA: Math.sqrt(Math.max(0, 1 - cosA * cosA)) };
}

/**
 * Test 2: does the sphere meet the cone? (Exact for an infinite cone of half-angle < 90 deg.)
 * @param {{ax: number, ay: number, az: number, cosA: number, sinA: number}} k
 * @param {ViewLight} l
 */
export function sphereMeetsCone(k, l) {
  const dist = Math.hypot(l.cx, l.cy, l.cz);
  if (dist <= l.r) return true;
  const sinB = l.r / dist, cosB = Math.sqrt(1 - sinB * sinB);
  const cosC = (k.ax * l.cx + k.ay * l.cy + k.az * l.cz) / dist;
  return cosC >= k.cosA * cosB - k.sinA * sinB;
}

/**
 * Test 4: the light against the box of a cluster of tile (tx, ty) between view depths d0 and d1
 * (grid.js clusterSlices), clipped to the sphere's depths.
 * @param {import('./grid.js').Grid} g @param {number} tx @param {number} ty @param {number} d0 @param {number} d1
 * @param {ViewLight} l
 */
export function lightMeetsCluster(g, tx, ty, d0, d1, l) {
  const dc = -l.cz;
  const a = Math.max(d0, dc - l.r), b = Math.min(d1, dc + l.r);
  if (a > b) return false;
  const [sx0, sx1, sy0, sy1] = tileSlopes(g, tx, ty);
  const x0 = Math.min(sx0 * a, sx0 * b), x1 = Math.max(sx1 * a, sx1 * b);
  const y0 = Math.min(sy0 * a, sy0 * b), y1 = Math.max(sy1 * a, sy1 * b);
  const z0 = -b, z1 = -a;
  const ex = Math.max(x0 - l.cx, 0, l.cx - x1);
  const ey = Math.max(y0 - l.cy, 0, l.cy - y1);
  const ez = Math.max(z0 - l.cz, 0, l.cz - z1);
  if (ex * ex + ey * ey + ez * ez > l.r * l.r) return false;
  return !l.spot || coneMeetsBox(l, x0, x1, y0, y1, z0, z1);
}

/**
 * The spot part of test 4: the light's cone against the sphere around the box
 * [x0, x1] x [y0, y1] x [z0, z1] (glsl/tests.glsl clConeMeetsBox).
 * @param {ViewLight} l @param {number} x0 @param {number} x1 @param {number} y0 @param {number} y1 @param {number} z0 @param {number} z1
 */
function coneMeetsBox(l, x0, x1, y0, y1, z0, z1) {
  const mx = (x0 + x1) / 2 - l.ax, my = (y0 + y1) / 2 - l.ay, mz = (z0 + z1) / 2 - l.az;
  const rho = Math.hypot(x1 - x0, y1 - y0, z1 - z0) / 2;
  const v1 = mx * l.dx + my * l.dy + mz * l.dz;
  const vv = mx * mx + my * my + mz * mz;
  const closest = l.cosOuter * Math.sqrt(Math.max(0, vv - v1 * v1)) - v1 * l.sinOuter;
  return !(closest > rho || v1 > rho + l.range || v1 < -rho);
}

/**
 * The parts of tile (tx, ty) (bit column + parts * row, grid.js tileParts) whose boxes between
 * view depths d0 and d1 the light meets: test 4 for each part, its sphere and, for a spot, its
 * cone. `widen` grows the radius, and each part's box in x and y, by that fraction of (r + |c|):
 * the GPU's 2^-14 (glsl/tests.glsl clSpherePartMask and clConePartMask follow this line by line)
 * lets a fragment's float32 projection land a rounding error across a cut; 0 gives the exact parts.
 * @param {import('./grid.js').Grid} g @param {number} tx @param {number} ty @param {number} parts
 * @param {number} d0 @param {number} d1 @param {ViewLight} l @param {number} [widen]
 */
export function lightPartMask(g, tx, ty, parts, d0, d1, l, widen = 2 ** -14) {
  const dc = -l.cz, a = Math.max(d0, dc - l.r), b = Math.min(d1, dc + l.r);
  if (a > b) return 0;
  const cuts = tileParts(g, tx, ty, parts);
  const w = (l.r + Math.hypot(l.cx, l.cy, l.cz)) * widen, r = l.r + w;
  const ez = Math.max(0, -b - l.cz, l.cz + a);
  /** each part's [low, high] between depths a and b, from the cuts s (glsl/tests.glsl clPartBoxes) @param {number[]} s */
  const spans = (s) => s.slice(0, parts).map((s0, k) => [Math.min(s0 * a, s0 * b), Math.max(s[k + 1] * a, s[k + 1] * b)]);
  const bx = spans(cuts.x), by = spans(cuts.y);
  /** @param {number[][]} sp @param {number} c */
  const gaps = (sp, c) => sp.map(([lo, hi]) => Math.max(0, lo - c, c - hi));
  const ex = gaps(bx, l.cx), ey = gaps(by, l.cy);
  let m = 0;
  for (let y = 0; y < parts; y++) {
    for (let x = 0; x < parts; x++) {
      if (ex[x] * ex[x] + ey[y] * ey[y] > r * r - ez * ez) continue;
      // the cone against the part's box grown by w in x and y
      if (l.spot && !coneMeetsBox(l, bx[x][0] - w, bx[x][1] + w, by[y][0] - w, by[y][1] + w, -b, -a)) continue;
      m |= 1 << (x + parts * y);
    }
  }
  return m;
}
