// The canonical benchmark scene "plaza" (docs/plaza.md): every number derives from here.

import { mulberry32 } from './random.js';
import { addBox, addGround, emptyMesh } from './geometry.js';

export const PLAZA_CAMERA = Object.freeze({ fovY: Math.PI / 3, near: 0.1, far: 200, eye: [0, 12, 40], target: [0, 0, 0], up: [0, 1, 0] });
export const PLAZA_MATERIAL = Object.freeze({ albedo: [0.8, 0.8, 0.8], roughness: 0.6, metallic: 0 });

/**
 * The 144 boxes (12 x 12, 7 m apart, 2 x h x 2 with h = 1 + (7 ix + 13 iz) % 5, on the ground) as
 * {center, size}: the mesh below, the playground's plaza and the other engines' pages build them from this.
 * @returns {{center: number[], size: number[]}[]}
 */
export function plazaBoxes() {
  const out = [];
  for (let ix = 0; ix < 12; ix++) for (let iz = 0; iz < 12; iz++) {
    const h = 1 + ((ix * 7 + iz * 13) % 5);
    out.push({ center: [(ix - 5.5) * 7, h / 2, (iz - 5.5) * 7], size: [2, h, 2] });
  }
  return out;
}

/** Ground 100 x 100 and the 12 x 12 boxes. @returns {import('./geometry.js').MeshArrays} */
export function plazaMesh() {
  const m = addGround(emptyMesh(), 100, 0, 10);
  for (const b of plazaBoxes()) addBox(m, b.center, b.size);
  return m;
}

/** @param {number} h @returns {number[]} HSV(h, 1, 1) as linear RGB */
export function hue(h) {
  /** @param {number} n */
  const k = (n) => (n + h * 6) % 6;
  /** @param {number} n */
  const f = (n) => 1 - Math.max(0, Math.min(k(n), 4 - k(n), 1));
  return [f(5), f(3), f(1)];
}

/**
 * N point lights from mulberry32(1234): x, z in [-50, 50], y in [0.5, 3], hue, intensity 1, range 4.
 * @param {number} n @param {{range?: number, intensity?: number}} [o]
 * @returns {import('../src/lights.js').LightSpec[]}
 */
export function plazaLights(n, o = {}) {
  const r = mulberry32(1234);
  /** @type {import('../src/lights.js').LightSpec[]} */ const out = [];
  for (let i = 0; i < n; i++) {
    const x = -50 + 100 * r(), z = -50 + 100 * r(), y = 0.5 + 2.5 * r(), h = r();
    out.push({ type: 'point', position: [x, y, z], color: hue(h), intensity: o.intensity ?? 1, range: o.range ?? 4 });
  }
  return out;
}
