// The reference culler must itself be conservative: every light that reaches a point of the
// view is in that point's cluster list. Checked by sampling points, in float64.
import { describe, expect, test } from 'vitest';
import { mat4 } from 'gl-matrix';
import { LIGHT_FLOATS } from '../src/index.js';
import { checkLight, clusterIndex, makeGrid, referenceCull, sliceOfDepth, slopeOfPixelX, spotSphere, tileOfPixel, viewLights } from '../src/reference/index.js';
import { mulberry32 } from '../scenes/random.js';
import { packLight } from '../src/lights.js';
import { slopeOfPixelY } from '../src/reference/grid.js';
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
    const ref = referenceCull(g, viewLights(view, packed, s.lights.length));
    const inv = mat4.invert(mat4.create(), view);
    const r = mulberry32(seed);
    let checked = 0;
    const misses = [];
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
      }
    }
    expect(misses).toEqual([]);
    expect(checked).toBeGreaterThan(100);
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
