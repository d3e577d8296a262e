// "indoor": a dense indoor scene of corridors and rooms on a 10 x 10 grid of 6 m cells, many
// small ceiling and wall lights (warm points, a share of downward spots). Procedural, seeded.

import { mulberry32 } from './random.js';
import { addBox, addGround, emptyMesh } from './geometry.js';

export const INDOOR_CAMERA = Object.freeze({ fovY: Math.PI / 2.4, near: 0.05, far: 80, eye: [-1.5, 1.7, -26], target: [1, 1.4, 0], up: [0, 1, 0] });
const CELL = 6, N = 10, HEIGHT = 3;

/** Floor, ceiling, and wall segments with door gaps (deterministic). */
export function indoorMesh() {
  const m = addGround(emptyMesh(), CELL * N, 0, 20);
  addBox(m, [0, HEIGHT + 0.05, 0], [CELL * N, 0.1, CELL * N]); // ceiling slab (its underside faces down)
  const r = mulberry32(77);
  const half = (CELL * N) / 2;
  for (let i = 0; i <= N; i++) for (let j = 0; j < N; j++) {
    // walls along x (at z = i*CELL) and along z (at x = i*CELL), each cell side with a door gap
    const a = -half + i * CELL, b = -half + j * CELL;
    const door = i > 0 && i < N && r() < 0.7;
    /** @param {number} x0 @param {number} x1 */
    const seg = (x0, x1) => x1 > x0 && addBox(m, [(x0 + x1) / 2, HEIGHT / 2, a], [x1 - x0, HEIGHT, 0.2]);
    /** @param {number} z0 @param {number} z1 */
    const segZ = (z0, z1) => z1 > z0 && addBox(m, [a, HEIGHT / 2, (z0 + z1) / 2], [0.2, HEIGHT, z1 - z0]);
    if (door) { seg(b, b + 2.2); seg(b + 3.8, b + CELL); } else seg(b, b + CELL);
    const door2 = i > 0 && i < N && r() < 0.7;
    if (door2) { segZ(b, b + 2.2); segZ(b + 3.8, b + CELL); } else segZ(b, b + CELL);
  }
  return m;
}

/**
 * n lights: ceiling points (80 %) and downward spots (20 %), warm colours, ranges 1.5..4 m.
 * @param {number} n @param {{seed?: number}} [o]
 * @returns {import('../src/lights.js').LightSpec[]}
 */
export function indoorLights(n, o = {}) {
  const r = mulberry32(o.seed ?? 4321);
  const half = (CELL * N) / 2;
  /** @type {import('../src/lights.js').LightSpec[]} */ const out = [];
  for (let i = 0; i < n; i++) {
    const x = -half + 0.3 + r() * (CELL * N - 0.6), z = -half + 0.3 + r() * (CELL * N - 0.6);
    const warm = [1, 0.75 + 0.2 * r(), 0.45 + 0.3 * r()];
    if (r() < 0.2) {
      out.push({ type: 'spot', position: [x, HEIGHT - 0.15, z], direction: [0.2 * (r() - 0.5), -1, 0.2 * (r() - 0.5)], color: warm,
        intensity: 2, range: 3 + r(), outerConeAngle: 0.5 + 0.4 * r(), innerConeAngle: 0.2 });
    } else {
      out.push({ type: 'point', position: [x, 0.4 + r() * (HEIGHT - 0.6), z], color: warm, intensity: 0.6 + r() * 0.6, range: 1.5 + 2.5 * r() });
    }
  }
  return out;
}
