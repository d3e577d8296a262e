// Seeded random scenes for the list and image tests: cameras anywhere, point and spot lights of
// all sizes, and the hard cases named in issue 2 (camera inside a light, lights behind the
// camera, lights crossing the near plane, spots aimed at and away from the camera, lights far
// outside the frustum).
import { mulberry32 } from '../../scenes/random.js';

const norm = (v) => { const l = Math.hypot(...v); return v.map((x) => x / l); };
const add = (a, b, s = 1) => a.map((x, i) => x + b[i] * s);

/** @param {() => number} r */
function randomDir(r) {
  const z = 2 * r() - 1, a = 2 * Math.PI * r(), s = Math.sqrt(1 - z * z);
  return [s * Math.cos(a), s * Math.sin(a), z];
}

/**
 * @param {number} seed
 * @returns {{seed: number, width: number, height: number, tileSize: number, slices: number, fovY: number, near: number, far: number,
 *            eye: number[], target: number[], lights: import('../../src/lights.js').LightSpec[], cases: Record<string, number[]>}}
 */
export function randomScene(seed) {
  const r = mulberry32(seed * 7919 + 17);
  const pick = (a) => a[Math.floor(r() * a.length)];
  const width = pick([64, 80, 96, 72, 50]), height = pick([48, 64, 40, 56, 33]);
  const tileSize = pick([8, 12, 16, 20, 32]), slices = pick([1, 4, 12, 24, 32]);
  const fovY = (30 + 80 * r()) * Math.PI / 180, near = pick([0.05, 0.1, 0.3, 1]), far = pick([50, 120, 300]);
  const eye = [40 * r() - 20, 20 * r() - 5, 40 * r() - 20];
  const fwd = norm(randomDir(r).map((x, i) => (i === 1 ? x * 0.5 : x)));
  const target = add(eye, fwd, 10);
  /** @type {import('../../src/lights.js').LightSpec[]} */ const lights = [];
  /** @type {Record<string, number[]>} */ const cases = {};
  const note = (k) => (cases[k] = cases[k] || []).push(lights.length);
  const color = () => [r(), r(), r()];
  const spot = (position, direction) => {
    const outer = (3 + 87 * r()) * Math.PI / 180;
    return { type: 'spot', position, direction, color: color(), intensity: 5 * r(), range: 1 + 12 * r(), outerConeAngle: outer, innerConeAngle: outer * r() };
  };
  const n = 60 + Math.floor(r() * 300);
  for (let i = 0; i < n; i++) {
    const k = r();
    if (k < 0.55) lights.push({ position: add(eye, randomDir(r), 60 * r()), range: 0.2 + 10 * r() ** 2, color: color(), intensity: 4 * r() });
    else if (k < 0.8) lights.push(spot(add(eye, randomDir(r), 40 * r()), randomDir(r)));
    else if (k < 0.84) { note('insideLight'); lights.push({ position: add(eye, randomDir(r), r()), range: 1.5 + 4 * r(), color: color() }); }
    else if (k < 0.89) { note('behindCamera'); lights.push({ position: add(eye, fwd, -(0.5 + 10 * r())), range: 0.5 + 8 * r(), color: color() }); }
    else if (k < 0.93) { note('crossingNear'); lights.push({ position: add(add(eye, fwd, near * (0.2 + 1.6 * r())), randomDir(r), 0.3 * r()), range: 0.2 + 2 * r(), color: color() }); }
    else if (k < 0.95) { note('spotAtCamera'); lights.push(spot(add(eye, fwd, 2 + 20 * r()), fwd.map((x) => -x))); }
    else if (k < 0.97) { note('spotAway'); lights.push(spot(add(eye, fwd, 1 + 20 * r()), fwd)); }
    else { note('farOutside'); lights.push({ position: add(eye, randomDir(r), 500 + 5000 * r()), range: 1 + 50 * r(), color: color() }); }
  }
  return { seed, width, height, tileSize, slices, fovY, near, far, eye, target, lights, cases };
}
