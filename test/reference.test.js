// The reference culler must itself be conservative: every light that reaches a point of the
// view is in that point's cluster list. Checked by sampling points, in float64.
import { describe, expect, test } from 'vitest';
import { mat4 } from 'gl-matrix';
import { LIGHT_FLOATS } from '../src/index.js';
import { checkLight, clusterIndex, makeGrid, referenceCull, sliceOfDepth, slopeOfPixelX, spotSphere, tileOfPixel, viewLights } from '../src/reference/index.js';
import { mulberry32 } from '../scenes/random.js';
import { packLight } from '../src/lights.js';
import { clusterSlices, partOfPixel, pixelOfSlopeX, pixelOfSlopeY, plainTile, slopeOfPixelY, tileSlopes } from '../src/reference/grid.js';
import { sphereDepthsInTile, lightPartMask } from '../src/reference/bounds.js';
import { TILE_PARTS } from '../passes/layout.js';
import { randomScene } from './helpers/scenes.js';

/** Does light i (packed, world space) reach world point p with a non-zero contribution? */
function reaches(packed, i, p) {
  const o = i * LIGHT_FLOATS;
  const dx = p[0] - packed[o], dy = p[1] - packed[o + 1], dz = p[2] - packed[o + 2];
  const d2 = dx * dx + dy * dy + dz * dz, r = packed[o + 3];
  if (!(d2 < r * r)) return false;
  const cosOuter = packed[o + 7];
  if (cosOuter < -1.5) return true;
  const d = Math.sqrt(d2);
  return (dx * packed[o + 8] + dy * packed[o + 9] + dz * packed[o + 10]) / d > cosOuter;
}

function pack(lights) {
  const packed = new Float32Array(lights.length * LIGHT_FLOATS);
  lights.forEach((l, i) => packLight(packed, i, checkLight(i, l), [0, 0, 0]));
  return packed;
}

describe('reference culler is conservative (point sampling)', () => {
  test.each(Array.from({ length: 12 }, (_, i) => i + 1))('scene %i', (seed) => {
    const s = randomScene(seed);
    const view = mat4.lookAt(mat4.create(), s.eye, s.target, [0, 1, 0]);
    const projection = mat4.perspective(mat4.create(), s.fovY, s.width / s.height, s.near, s.far);
    const g = makeGrid({ width: s.width, height: s.height, tileSize: s.tileSize, slices: s.slices, near: s.near, far: s.far, projection });
    const packed = pack(s.lights);
    const vl = viewLights(view, packed, s.lights.length);
    const ref = referenceCull(g, vl);
    const inv = mat4.invert(mat4.create(), view);
    const r = mulberry32(seed);
    let checked = 0;
    const misses = [], depthMisses = [];
    for (let k = 0; k < 6000; k++) {
      const px = r() * s.width, py = r() * s.height;
      const d = s.near * Math.pow(s.far * 2 / s.near, r()); // log-uniform depth, also beyond far
      const v = [slopeOfPixelX(g, px) * d, slopeOfPixelY(g, py) * d, -d];
      const w = [0, 1, 2].map((j) => inv[j] * v[0] + inv[4 + j] * v[1] + inv[8 + j] * v[2] + inv[12 + j]);
      const [tx, ty] = tileOfPixel(g, px, py);
      const list = ref.lists[clusterIndex(g, tx, ty, sliceOfDepth(g, d))];
      for (let i = 0; i < s.lights.length; i++) {
        if (!reaches(packed, i, w)) continue;
        checked++;
        if (!list.includes(i) && misses.length < 5) misses.push(`light ${i} at pixel (${px}, ${py}) depth ${d}`);
        // the depths (sphereDepthsInTile) and the parts of the tile (lightPartMask, exact) a record
        // entry keeps for the light hold the point's
        const L = vl[i], [a, b] = sphereDepthsInTile(tileSlopes(g, tx, ty), L.cx, L.cy, L.cz, L.r);
        if (!(d >= a && d <= b) && depthMisses.length < 5) depthMisses.push(`light ${i} at pixel (${px}, ${py}) depth ${d} outside [${a}, ${b}]`);
        const j = sliceOfDepth(g, d), { d0, d1 } = clusterSlices(g, plainTile(g), j), [qx, qy] = partOfPixel(g, tx, ty, TILE_PARTS, px, py);
        if (!(lightPartMask(g, tx, ty, TILE_PARTS, d0, d1, L, 0) & (1 << (qx + TILE_PARTS * qy))) && depthMisses.length < 5) depthMisses.push(`light ${i} at pixel (${px}, ${py}) depth ${d}: part (${qx}, ${qy}) not in the mask`);
      }
    }
    expect(misses).toEqual([]);
    expect(depthMisses).toEqual([]);
    expect(checked).toBeGreaterThan(100);
  });
});

/** The grid of the parts tests: 320x180, 15 px tiles, 16 slices. */
function partsGrid() {
  const projection = mat4.perspective(mat4.create(), 1, 320 / 180, 0.1, 200);
  return makeGrid({ width: 320, height: 180, tileSize: 15, slices: 16, near: 0.1, far: 200, projection });
}

/**
 * A random cluster of grid g (beyond slice 0), a depth d inside it and a tile's width there.
 * @param {import('../src/reference/grid.js').Grid} g @param {() => number} r
 */
function randomCluster(g, r) {
  const tx = Math.floor(r() * g.tilesX), ty = Math.floor(r() * g.tilesY), j = 1 + Math.floor(r() * (g.slices - 1));
  const { d0, d1 } = clusterSlices(g, plainTile(g), j);
  const d = d0 + (d1 - d0) * r();
  return { tx, ty, j, d0, d1, d, across: (slopeOfPixelX(g, g.tileSize) - slopeOfPixelX(g, 0)) * d };
}

/**
 * Draws n points in the sphere (cx, cy, cz, r) of L; those `lit` accepts and that lie in cluster c
 * (its tile's pixels, its depths) must find their part's bit in mask m. Pushes up to 5 misses;
 * returns how many points lay inside.
 * @param {import('../src/reference/grid.js').Grid} g @param {ReturnType<typeof randomCluster>} c
 * @param {{cx: number, cy: number, cz: number, r: number}} L @param {number} m
 * @param {(x: number, y: number, z: number) => boolean} lit @param {number} n @param {() => number} r @param {string[]} misses
 */
function checkParts(g, c, L, m, lit, n, r, misses) {
  let inside = 0;
  for (let q = 0; q < n; q++) {
    const x = L.cx + L.r * (2 * r() - 1), y = L.cy + L.r * (2 * r() - 1), z = L.cz + L.r * (2 * r() - 1);
    if ((x - L.cx) ** 2 + (y - L.cy) ** 2 + (z - L.cz) ** 2 > L.r * L.r || !lit(x, y, z)) continue;
    const pd = -z, px = pixelOfSlopeX(g, x / pd), py = pixelOfSlopeY(g, y / pd);
    if (!(pd >= c.d0 && pd <= c.d1 && px < g.width && py < g.height && Math.floor(px / g.tileSize) === c.tx && Math.floor(py / g.tileSize) === c.ty)) continue;
    inside++;
    const [qx, qy] = partOfPixel(g, c.tx, c.ty, TILE_PARTS, px, py);
    if (!(m & (1 << (qx + TILE_PARTS * qy))) && misses.length < 5) misses.push(`tile (${c.tx}, ${c.ty}) slice ${c.j}, light ${JSON.stringify(L)}: part (${qx}, ${qy}) of pixel (${px}, ${py}) not in ${m.toString(2)}`);
  }
  return inside;
}

describe('parts of a tile a sphere meets (lightPartMask, the record entries\' masks)', () => {
  // Spheres beside, across and around random clusters of a 320x180 grid; points drawn in the
  // sphere, those inside the cluster (its tile's pixels, its depths) must find their part's bit
  // in the mask, and the mask leaves parts out where the sphere covers only some of the tile.
  test('holds the part of every point of the sphere inside the cluster, and leaves parts out', () => {
    const g = partsGrid(), r = mulberry32(77);
    let inside = 0, partial = 0;
    const misses = [];
    for (let k = 0; k < 1200; k++) {
      const c = randomCluster(g, r), rad = c.across * (0.1 + 1.5 * r());
      const sx = slopeOfPixelX(g, (c.tx + 3 * r() - 1) * g.tileSize), sy = slopeOfPixelY(g, (c.ty + 3 * r() - 1) * g.tileSize);
      const L = { cx: sx * c.d, cy: sy * c.d, cz: -c.d, r: rad };
      const m = lightPartMask(g, c.tx, c.ty, TILE_PARTS, c.d0, c.d1, /** @type {any} */ (L), 0);
      if (m !== 0 && m !== (1 << (TILE_PARTS * TILE_PARTS)) - 1) partial++;
      inside += checkParts(g, c, L, m, () => true, 3000, r, misses);
    }
    expect(misses).toEqual([]);
    expect(inside).toBeGreaterThan(10000);
    expect(partial).toBeGreaterThan(100);
  });
});

/** @param {number[]} v */
const unit = (v) => { const n = Math.hypot(v[0], v[1], v[2]) || 1; return [v[0] / n, v[1] / n, v[2] / n]; };

describe('parts of a tile a spot lights (lightPartMask with a cone)', () => {
  // Spots aimed across random clusters of a 320x180 grid: points drawn in the bounding sphere,
  // those the spot lights (inside its range and cone) and inside the cluster must find their
  // part's bit; the cone must also clear parts that the bounding sphere alone would keep.
  test('holds the part of every point the spot lights inside the cluster, and the cone clears parts', () => {
    const g = partsGrid(), r = mulberry32(78);
    let inside = 0, cleared = 0;
    const misses = [];
    for (let k = 0; k < 1500; k++) {
      const c = randomCluster(g, r);
      // the apex some way off a point P of the cluster, the axis aimed beside P by about the cone's
      // radius there (so that the cone's edge crosses the tile), the cone 5-65 deg
      const range = c.across * (2 + 6 * r()), outer = (5 + 60 * r()) * Math.PI / 180, D = range * (0.2 + 0.6 * r());
      const P = [slopeOfPixelX(g, (c.tx + r()) * g.tileSize) * c.d, slopeOfPixelY(g, (c.ty + r()) * g.tileSize) * c.d, -c.d];
      const u = unit([r() - 0.5, r() - 0.5, r() - 0.5]), ax = P[0] - u[0] * D, ay = P[1] - u[1] * D, az = P[2] - u[2] * D;
      const rc = D * Math.tan(outer) * (0.5 + r()), side = unit([r() - 0.5, r() - 0.5, r() - 0.5]);
      const [dx, dy, dz] = unit([u[0] * D + side[0] * rc, u[1] * D + side[1] * rc, u[2] * D + side[2] * rc]);
      const cosOuter = Math.cos(outer), sinOuter = Math.sin(outer), [off, rad] = spotSphere(range, cosOuter, sinOuter);
      const L = { cx: ax + dx * off, cy: ay + dy * off, cz: az + dz * off, r: rad, spot: true, ax, ay, az, range, dx, dy, dz, cosOuter, sinOuter };
      const m = lightPartMask(g, c.tx, c.ty, TILE_PARTS, c.d0, c.d1, L, 0);
      if (m !== lightPartMask(g, c.tx, c.ty, TILE_PARTS, c.d0, c.d1, { ...L, spot: false }, 0)) cleared++;
      const lit = (/** @type {number} */ x, /** @type {number} */ y, /** @type {number} */ z) => {
        const vx = x - ax, vy = y - ay, vz = z - az, vl = Math.hypot(vx, vy, vz);
        return vl < range && vx * dx + vy * dy + vz * dz >= cosOuter * vl;
      };
      inside += checkParts(g, c, L, m, lit, 2000, r, misses);
    }
    expect(misses).toEqual([]);
    expect(inside).toBeGreaterThan(10000);
    expect(cleared).toBeGreaterThan(50);
  });
});

describe('sphere depths inside a tile (sphereDepthsInTile, the record entries\' depth steps)', () => {
  // Spheres beside, across and around random tile pyramids; points drawn in the sphere, those
  // inside the pyramid must lie within the depths the function gives, and the depths narrow
  // the sphere's own [dc - r, dc + r] when the sphere stands off the pyramid's axis.
  test('hold every depth of the sphere inside the pyramid, and narrow off-axis spheres', () => {
    const r = mulberry32(77);
    let inside = 0, narrowed = 0;
    const misses = [];
    for (let k = 0; k < 400; k++) {
      const sx0 = -0.8 + 1.4 * r(), sy0 = -0.6 + 1.0 * r();
      const s = /** @type {[number, number, number, number]} */ ([sx0, sx0 + 0.002 + 0.2 * r(), sy0, sy0 + 0.002 + 0.2 * r()]);
      const d = 1 + 60 * r(), rad = 0.2 + 6 * r();
      const cx = (s[0] + (s[1] - s[0]) * (3 * r() - 1)) * d, cy = (s[2] + (s[3] - s[2]) * (3 * r() - 1)) * d, cz = -d;
      const [a, b] = sphereDepthsInTile(s, cx, cy, cz, rad);
      expect(a).toBeGreaterThanOrEqual(d - rad);
      expect(b).toBeLessThanOrEqual(d + rad);
      if (b - a < 2 * rad * 0.99) narrowed++;
      for (let n = 0; n < 3000; n++) {
        const x = cx + rad * (2 * r() - 1), y = cy + rad * (2 * r() - 1), z = cz + rad * (2 * r() - 1);
        if ((x - cx) ** 2 + (y - cy) ** 2 + (z - cz) ** 2 > rad * rad) continue;
        const pd = -z;
        if (!(pd > 0 && x / pd >= s[0] && x / pd <= s[1] && y / pd >= s[2] && y / pd <= s[3])) continue;
        inside++;
        if (!(pd >= a && pd <= b) && misses.length < 5) misses.push(`tile ${s}, sphere (${cx}, ${cy}, ${cz}) r ${rad}: depth ${pd} outside [${a}, ${b}]`);
      }
    }
    expect(misses).toEqual([]);
    expect(inside).toBeGreaterThan(10000);
    expect(narrowed).toBeGreaterThan(100);
  });
});

describe('spot bounding sphere', () => {
  test('contains the whole cone volume for 0.5..90 degree half-angles', () => {
    for (const deg of [0.25, 1, 10, 30, 44.9, 45, 45.1, 60, 80, 89.5, 90]) {
      const a = (deg * Math.PI) / 180, range = 3;
      const [off, rad] = spotSphere(range, Math.cos(a), Math.sin(a));
      for (let i = 0; i <= 200; i++) {
        const t = (a * i) / 200;
        for (const len of [0, range * 0.5, range]) {
          const x = len * Math.sin(t), z = len * Math.cos(t); // axis along z
          expect(Math.hypot(x, z - off)).toBeLessThanOrEqual(rad * (1 + 1e-12));
        }
      }
      expect(rad).toBeLessThanOrEqual(range);
    }
  });
});
