import { describe, expect, test } from 'vitest';
import { mat4 } from 'gl-matrix';
import { REFINE, axisSlopeBounds, clusterCoords, clusterIndex, fineSliceOfDepth, makeGrid, nearFarFromProjection, projectionParams, sliceDepthRange, sliceOfDepth, tileOfPixel } from '../src/reference/index.js';
import { mulberry32 } from '../scenes/random.js';
import { pixelOfSlopeX, slopeOfPixelX, slopeOfPixelY, pixelOfSlopeY } from '../src/reference/grid.js';

const proj = mat4.perspective(mat4.create(), Math.PI / 3, 16 / 9, 0.1, 200);
const grid = (o = {}) => makeGrid({ width: 1280, height: 720, tileSize: 64, slices: 24, near: 0.1, far: 200, projection: proj, ...o });

describe('slices', () => {
  const g = grid();
  test('fine slice 0 ends at sliceNear; exponential after it; a slice is REFINE fine slices; the last is open', () => {
    expect(g.sliceNear).toBeCloseTo(200 / 500, 12);
    expect(sliceOfDepth(g, 0.1)).toBe(0);
    expect(fineSliceOfDepth(g, g.sliceNear * (1 - 1e-12))).toBe(0);
    expect(fineSliceOfDepth(g, g.sliceNear)).toBe(1);
    for (const d of [0.1, 0.5, 3, 40, 199]) expect(sliceOfDepth(g, d)).toBe(Math.floor(fineSliceOfDepth(g, d) / REFINE));
    expect(sliceOfDepth(g, sliceDepthRange(g, 1)[0] * (1 + 1e-12))).toBe(1);
    expect(sliceOfDepth(g, 199.999)).toBe(23);
    expect(sliceOfDepth(g, 1e9)).toBe(23);
    expect(sliceOfDepth(g, Infinity)).toBe(23);
  });
  test('every boundary: depths just below and above land in the neighbouring slices', () => {
    for (let s = 1; s < g.slices; s++) {
      const [d0] = sliceDepthRange(g, s);
      expect(sliceOfDepth(g, d0 * (1 + 1e-9))).toBe(s);
      expect(sliceOfDepth(g, d0 * (1 - 1e-9))).toBe(s - 1);
      expect(sliceDepthRange(g, s - 1)[1]).toBeCloseTo(d0, 10);
    }
    expect(sliceDepthRange(g, 0)[0]).toBe(0.1);
    expect(sliceDepthRange(g, 23)[1]).toBe(Infinity);
    // the exponential slices have equal depth ratios
    const ratio = (s) => sliceDepthRange(g, s)[1] / sliceDepthRange(g, s)[0];
    for (let s = 2; s < 23; s++) expect(ratio(s)).toBeCloseTo(ratio(1), 9);
  });
  test('monotonic, and NaN / negative / behind-camera depths give slice 0', () => {
    let prev = 0;
    for (let d = 0.05; d < 500; d *= 1.01) { const s = sliceOfDepth(g, d); expect(s).toBeGreaterThanOrEqual(prev); prev = s; }
    for (const d of [NaN, -1, -Infinity, 0]) expect(sliceOfDepth(g, d)).toBe(0);
  });
  test('one slice, and an explicit sliceNear', () => {
    expect(sliceOfDepth(grid({ slices: 1 }), 50)).toBe(0);
    const h = grid({ sliceNear: 5 });
    expect(fineSliceOfDepth(h, 4.99)).toBe(0);
    expect(fineSliceOfDepth(h, 5)).toBe(1);
    expect(() => grid({ sliceNear: 300 })).toThrow(/sliceNear=300, must be a finite number in \[0.1, 200\)/);
  });
});

describe('tiles and clusters', () => {
  const g = grid({ width: 100, height: 70, tileSize: 32 });
  test('tile counts round up; the last tile is partial', () => {
    expect([g.tilesX, g.tilesY]).toEqual([4, 3]);
    expect(tileOfPixel(g, 0.5, 0.5)).toEqual([0, 0]);
    expect(tileOfPixel(g, 31.5, 32.5)).toEqual([0, 1]);
    expect(tileOfPixel(g, 32, 0)).toEqual([1, 0]);
    expect(tileOfPixel(g, 99.5, 69.5)).toEqual([3, 2]);
    expect(tileOfPixel(g, -5, 1e9)).toEqual([0, 2]);
  });
  test('cluster index round trip', () => {
    for (let c = 0; c < g.clusterCount; c++) expect(clusterIndex(g, ...clusterCoords(g, c))).toBe(c);
    expect(g.clusterCount).toBe(4 * 3 * 24);
  });
  test('pixel <-> slope', () => {
    for (const px of [0, 13.5, 50, 100]) expect(pixelOfSlopeX(g, slopeOfPixelX(g, px))).toBeCloseTo(px, 9);
    for (const py of [0, 35, 70]) expect(pixelOfSlopeY(g, slopeOfPixelY(g, py))).toBeCloseTo(py, 9);
    // centre pixel of a symmetric frustum looks straight ahead
    expect(slopeOfPixelX(g, 50)).toBeCloseTo(0, 12);
  });
});

describe('projection', () => {
  test('perspective, off-axis; orthographic and skew are rejected by name', () => {
    expect(projectionParams(proj).p02).toBe(0);
    const off = mat4.frustum(mat4.create(), -0.05, 0.15, -0.1, 0.05, 0.1, 100);
    const p = projectionParams(off);
    expect(p.p02).toBeCloseTo((0.15 + -0.05) / 0.2, 9);
    expect(() => projectionParams(mat4.ortho(mat4.create(), -1, 1, -1, 1, 0.1, 10))).toThrow(/orthographic projections are not supported/);
    const skew = mat4.clone(proj); skew[4] = 0.3;
    expect(() => projectionParams(skew)).toThrow(/m\[4\]=0.3/);
  });
  test('near/far from a finite matrix; null for an infinite far plane', () => {
    const nf = nearFarFromProjection(proj);
    expect(nf.near).toBeCloseTo(0.1, 6); // gl-matrix stores float32
    expect(nf.far).toBeCloseTo(200, 2);
    expect(nearFarFromProjection(mat4.perspective(mat4.create(), 1, 1, 0.1, Infinity))).toBeNull();
  });
});

describe('projected-sphere bounds against brute-force sampling of the sphere', () => {
  // Sample the solid sphere cut at depth >= n (surface points, near-plane disk points and
  // interior points), and compare the extreme slopes with the closed form.
  const r = mulberry32(42);
  const cases = [];
  for (let i = 0; i < 400; i++) {
    const kind = i % 4;
    const n = [0.1, 0.01, 1, 1e-4][i % 4];
    const rad = 0.05 + 10 * r();
    let u = (r() * 2 - 1) * 20, d = (r() * 2 - 1) * 30;
    if (kind === 1) { u = (r() * 2 - 1) * rad * 0.7; d = (r() * 2 - 1) * rad * 0.7; } // eye inside
    if (kind === 2) d = n + (r() * 2 - 1) * rad; // crossing the near line
    if (kind === 3) d = -r() * rad; // behind the eye, reaching forward
    cases.push({ u, d, rad, n });
  }
  test.each(cases.map((c, i) => [i, c]))('case %i', (_, { u, d, rad, n }) => {
    const b = axisSlopeBounds(u, d, rad, n);
    let lo = Infinity, hi = -Infinity, any = false;
    const take = (pu, pd) => { if (pd >= n) { any = true; lo = Math.min(lo, pu / pd); hi = Math.max(hi, pu / pd); } };
    for (let k = 0; k < 20000; k++) { const a = (2 * Math.PI * k) / 20000; take(u + rad * Math.cos(a), d + rad * Math.sin(a)); }
    if (Math.abs(n - d) <= rad) { const h = Math.sqrt(rad * rad - (n - d) ** 2); for (let k = 0; k <= 200; k++) take(u - h + (2 * h * k) / 200, n); }
    if (!any) { expect(b).toBeNull(); return; }
    expect(b).not.toBeNull();
    const tol = (x) => 1e-9 * (1 + Math.abs(x));
    expect(b[0]).toBeLessThanOrEqual(lo + tol(lo)); // conservative
    expect(b[1]).toBeGreaterThanOrEqual(hi - tol(hi));
    const span = Math.max(hi - lo, 1e-9);
    expect((lo - b[0]) / span).toBeLessThan(1e-3); // and tight: sampled extremes reach it
    expect((b[1] - hi) / span).toBeLessThan(1e-3);
  });
});
