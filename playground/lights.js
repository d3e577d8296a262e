// The lights of the current settings: scene lights (seeded) with the controls applied (radius or
// intensity cut-off, intensity, spot fraction), packed once into the store layout; and the CPU
// animation path, which writes every light through the public API each frame.

import { LIGHT_FLOATS, packLights, rangeForIntensity } from 'webgl-clustered-lights';
import { MOTION_FLOATS, moveLight } from './motion.js';
import { SCENES, sceneLights } from './scenes/index.js';

/**
 * @typedef {object} LightSet
 * @property {number} count
 * @property {Record<string, any>[]} specs what the CPU path hands cl.setLights (mutated in place)
 * @property {Float32Array} base packed at t = 0 (LIGHT_FLOATS per light, the store layout)
 * @property {Float32Array} motion 4 floats per light (see motion.js)
 * @property {number} spots how many are spot lights
 */

/**
 * @param {Record<string, any>} s playground state
 * @returns {LightSet}
 */
export function makeLights(s) {
  const scene = SCENES[s.scene];
  const raw = sceneLights(scene, s.lights, s.seed, s.spots);
  const count = raw.length;
  const base = new Float32Array(count * LIGHT_FLOATS), motion = new Float32Array(count * MOTION_FLOATS);
  /** @type {any[]} */ const specs = new Array(count);
  let spots = 0;
  for (let i = 0; i < count; i++) {
    const L = raw[i];
    const intensity = L.intensity * s.intensity;
    const peak = intensity * Math.max(L.color[0], L.color[1], L.color[2], 1e-6);
    const range = s.falloff === 'cutoff' ? rangeForIntensity(peak, s.cutoff) : L.range * s.radius;
    /** @type {any} */ const spec = { type: L.type, position: L.position.slice(), color: L.color, intensity, range };
    if (L.type === 'spot') {
      spots++;
      spec.direction = (L.direction || [0, -1, 0]).slice();
      spec.outerConeAngle = L.outerConeAngle ?? Math.PI / 4;
      spec.innerConeAngle = Math.min(L.innerConeAngle ?? 0, spec.outerConeAngle);
    }
    packLights([spec], base, { start: i });
    if (spec.direction) spec.direction = [...base.subarray(i * LIGHT_FLOATS + 8, i * LIGHT_FLOATS + 11)]; // the unit direction
    motion.set(L.motion, i * MOTION_FLOATS);
    specs[i] = spec;
  }
  return { count, specs, base, motion, spots };
}

/**
 * CPU animation: move every light to time t and write them all (cl.setLights checks and packs
 * each one, and the next update() uploads them). This is the per-light CPU work that GPU
 * lights remove.
 * @param {LightSet} L @param {number} t @param {{setLights: (l: any[]) => void}} cl
 */
export function animateOnCpu(L, t, cl) {
  const unused = [0, 0, 0];
  for (let i = 0; i < L.count; i++) {
    const sp = /** @type {any} */ (L.specs[i]);
    moveLight(L.base, L.motion, i, t, sp.position, sp.direction || unused);
  }
  cl.setLights(L.specs);
  return L.count;
}
