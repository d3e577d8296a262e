// "boxes": seeded random box scenes with mixed point and spot lights, for measuring how tight the
// lists are away from the plaza's regular layout (issue 12: lights evaluated per fragment over
// lights that reach it, on scenes nobody tuned for). Each seed gives a ground of 80 x 80 m, 40-100
// boxes of every proportion (slabs, towers, walls), a camera somewhere above the ground looking
// across it, and lights of ranges 1-8 m: about 60 % points floating between the boxes, 40 %
// spots of every cone width aimed anywhere from straight down to level. Procedural, no downloads.

import { mulberry32 } from './random.js';
import { addBox, addGround, emptyMesh } from './geometry.js';
import { hue } from './plaza.js';

const SIZE = 80;

/** @param {number} seed */
const rng = (seed) => mulberry32(0x9e3779b1 ^ (seed * 2654435761));

/**
 * The boxes of a seed as {center, size}.
 * @param {number} seed
 */
export function boxesOf(seed) {
  const r = rng(seed);
  const n = 40 + Math.floor(r() * 61);
  /** @type {{center: number[], size: number[]}[]} */ const out = [];
  for (let i = 0; i < n; i++) {
    const kind = r();
    // a slab, a tower or a wall, anywhere on the ground
    const size = kind < 0.3 ? [2 + 8 * r(), 0.3 + r(), 2 + 8 * r()] : kind < 0.7 ? [1 + 3 * r(), 3 + 12 * r(), 1 + 3 * r()] : r() < 0.5 ? [6 + 14 * r(), 1 + 4 * r(), 0.3] : [0.3, 1 + 4 * r(), 6 + 14 * r()];
    const x = (r() - 0.5) * (SIZE - 8), z = (r() - 0.5) * (SIZE - 8);
    out.push({ center: [x, size[1] / 2, z], size });
  }
  return out;
}

/** The mesh of a seed: ground and boxes. @param {number} seed */
export function boxesMesh(seed) {
  const m = addGround(emptyMesh(), SIZE, 0, 16);
  for (const b of boxesOf(seed)) addBox(m, b.center, b.size);
  return m;
}

/**
 * The camera of a seed: 2-20 m up near the edge of the ground, looking across it.
 * @param {number} seed
 */
export function boxesCamera(seed) {
  const r = rng(seed + 1000);
  const a = 2 * Math.PI * r(), d = 25 + 15 * r(), y = 2 + 18 * r();
  const eye = [d * Math.cos(a), y, d * Math.sin(a)];
  const target = [(r() - 0.5) * 20, 0.5 * r() * y, (r() - 0.5) * 20];
  return Object.freeze({ fovY: (50 + 30 * r()) * Math.PI / 180, near: 0.1, far: 150, eye, target, up: [0, 1, 0] });
}

/**
 * n lights of a seed (the same seed's boxes stand between them; some lights sit inside a box,
 * which is allowed: they light its inside and nothing visible).
 * @param {number} seed @param {number} n
 * @returns {import('../src/lights.js').LightSpec[]}
 */
export function boxesLights(seed, n) {
  const r = rng(seed + 2000);
  /** @type {import('../src/lights.js').LightSpec[]} */ const out = [];
  for (let i = 0; i < n; i++) {
    const position = [(r() - 0.5) * SIZE, 0.3 + 6 * r(), (r() - 0.5) * SIZE];
    const color = hue(r()), range = 1 + 7 * r() * r(); // mostly short, a few long
    if (r() < 0.4) {
      const tilt = r() * Math.PI / 2, az = 2 * Math.PI * r(); // from straight down to level
      const direction = [Math.sin(tilt) * Math.cos(az), -Math.cos(tilt), Math.sin(tilt) * Math.sin(az)];
      const outer = (5 + 80 * r()) * Math.PI / 180;
      out.push({ type: 'spot', position, direction, color, intensity: 2, range, outerConeAngle: outer, innerConeAngle: outer * r() });
    } else {
      out.push({ type: 'point', position, color, intensity: 1, range });
    }
  }
  return out;
}
