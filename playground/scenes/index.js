// The playground's scenes, all procedural (no files to fetch). Each scene gives its geometry as
// parts (mesh + material; alpha < 1 marks a transparent part), a generator for light i from a
// per-light random stream, its camera and clip range, and the control defaults it wants.

import { mulberry32 } from '../../scenes/random.js';
import { glass } from './glass.js';
import { indoor } from './indoor.js';
import { plaza } from './plaza.js';
import { stress } from './stress.js';

/**
 * @typedef {{position: number[], normal: number[]}} MeshArrays
 * @typedef {{mesh: MeshArrays, albedo: number[], roughness: number, metallic: number, alpha?: number, centre?: number[]}} Part
 * @typedef {{position: number[], color: number[], intensity: number, range: number, direction?: number[],
 *   innerConeAngle?: number, outerConeAngle?: number, motion: number[]}} SceneLight
 *   motion: [phase, orbit radius (m), angular speed (rad/s), vertical amplitude (m)]
 * @typedef {object} Scene
 * @property {string} title
 * @property {string} about one line for the stats panel
 * @property {{lights: number, spots: number, exposure: number, cam: 'orbit' | 'fly', target: number[], dist: number, yaw: number, pitch: number, fov: number}} defaults
 * @property {number} near
 * @property {number} far
 * @property {number[]} sky clear colour (display sRGB)
 * @property {() => Part[]} parts
 * @property {(r: () => number, spot: boolean) => SceneLight} light
 */

/** @type {Record<string, Scene>} */
export const SCENES = { plaza, indoor, stress, glass };

/**
 * The lights of a scene: light i comes from its own seeded stream, so the first n lights are the
 * same whatever the count, and a spot fraction change keeps every light's place.
 * @param {Scene} scene @param {number} n @param {number} seed @param {number} spots fraction 0..1
 * @returns {(SceneLight & {type: 'point' | 'spot'})[]}
 */
export function sceneLights(scene, n, seed, spots) {
  const out = new Array(n);
  for (let i = 0; i < n; i++) {
    const r = mulberry32((Math.imul(seed, 0x9e3779b1) ^ Math.imul(i + 1, 0x85ebca77)) >>> 0);
    r(); r(); // the first outputs of nearby seeds are correlated; skip them
    const spot = r() < spots;
    out[i] = { ...scene.light(r, spot), type: spot ? 'spot' : 'point' };
  }
  return out;
}
