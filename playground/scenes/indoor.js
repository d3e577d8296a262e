// "indoor": a dense indoor scene of corridors and rooms on a 10 x 10 grid of 6 m cells, walls
// with door gaps, a ceiling, and many small warm lights (points, and a share of downward
// spots under the ceiling). A copy of scenes/indoor.js that imports the library by name.

import { mulberry32 } from '../../scenes/random.js';
import { addBox, addGround, emptyMesh } from '../../scenes/geometry.js';
import { lookFrom } from './util.js';

const CELL = 6, N = 10, HEIGHT = 3, HALF = (CELL * N) / 2;

/** Walls along x (at z = a) and along z (at x = a), each cell side with a door gap (seeded). */
function walls() {
  const m = emptyMesh();
  const r = mulberry32(77);
  for (let i = 0; i <= N; i++) for (let j = 0; j < N; j++) {
    const a = -HALF + i * CELL, b = -HALF + j * CELL;
    /** @param {number} x0 @param {number} x1 */
    const seg = (x0, x1) => x1 > x0 && addBox(m, [(x0 + x1) / 2, HEIGHT / 2, a], [x1 - x0, HEIGHT, 0.2]);
    /** @param {number} z0 @param {number} z1 */
    const segZ = (z0, z1) => z1 > z0 && addBox(m, [a, HEIGHT / 2, (z0 + z1) / 2], [0.2, HEIGHT, z1 - z0]);
    if (i > 0 && i < N && r() < 0.7) { seg(b, b + 2.2); seg(b + 3.8, b + CELL); } else seg(b, b + CELL);
    if (i > 0 && i < N && r() < 0.7) { segZ(b, b + 2.2); segZ(b + 3.8, b + CELL); } else segZ(b, b + CELL);
  }
  return m;
}

/** @type {import('./index.js').Scene} */
export const indoor = {
  title: 'Indoor corridors',
  about: '60 x 60 m of rooms and corridors under a 3 m ceiling, many small warm lights',
  defaults: { lights: 4096, spots: 0.2, exposure: 2, cam: 'fly', ...lookFrom([-15, 1.6, -29.5], [-15, 1.45, -27.5]), fov: 75 },
  near: 0.05,
  far: 80,
  sky: [0, 0, 0],
  parts() {
    const floor = addGround(emptyMesh(), CELL * N, 0, 20);
    const ceiling = addBox(emptyMesh(), [0, HEIGHT + 0.05, 0], [CELL * N, 0.1, CELL * N]);
    return [
      { mesh: floor, albedo: [0.55, 0.45, 0.35], roughness: 0.5, metallic: 0 },
      { mesh: ceiling, albedo: [0.85, 0.85, 0.82], roughness: 0.9, metallic: 0 },
      { mesh: walls(), albedo: [0.75, 0.75, 0.72], roughness: 0.7, metallic: 0 },
    ];
  },
  light(r, spot) {
    const x = -HALF + 0.3 + r() * (CELL * N - 0.6), z = -HALF + 0.3 + r() * (CELL * N - 0.6);
    const warm = [1, 0.75 + 0.2 * r(), 0.45 + 0.3 * r()];
    const y = 0.4 + r() * (HEIGHT - 0.8), a = r(), b = r(), c = r();
    const motion = [2 * Math.PI * r(), 0.2 + 0.4 * r(), 0.3 + 0.7 * r(), spot ? 0 : Math.min(0.3, y - 0.2)];
    return spot
      ? { position: [x, HEIGHT - 0.15, z], direction: [0.2 * (a - 0.5), -1, 0.2 * (b - 0.5)], color: warm, intensity: 2,
        range: 3 + c, outerConeAngle: 0.5 + 0.4 * a, innerConeAngle: 0.2, motion }
      : { position: [x, y, z], color: warm, intensity: 0.6 + 0.6 * a, range: 1.5 + 2.5 * b, motion };
  },
};
