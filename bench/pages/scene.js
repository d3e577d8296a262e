// The scene definitions every bench page shares (ours, Babylon.js, PlayCanvas, three.js): the
// numbers come from scenes/plaza.js, scenes/indoor.js and scenes/boxes.js, so all engines render the same lights
// from the same camera. The cut-off eps sets each light's range = sqrt(intensity / eps).

import { mat4 } from 'gl-matrix';
import { boxesCamera, boxesLights, boxesMesh } from '../../scenes/boxes.js';
import { INDOOR_CAMERA, indoorLights, indoorMesh } from '../../scenes/indoor.js';
import { PLAZA_CAMERA, PLAZA_MATERIAL, plazaLights, plazaMesh } from '../../scenes/plaza.js';

/** The plaza's own cut-off: intensity 1, range 4 (docs/plaza.md) is eps = 1/16. */
export const PLAZA_EPS = 1 / 16;

/** The plaza seen from 1.6 m up at its edge, along a row of boxes: depth from 0.5 m to past the far side. */
export const STREET_CAMERA = Object.freeze({ ...PLAZA_CAMERA, eye: [0.3, 1.6, 48], target: [0.3, 1.2, 0] });

/**
 * The same lights re-indexed in spatial order, as an application would do it (a Z-order curve
 * over x and z, 1,024 cells a side over their extent; the bench uses the library through its
 * published names only, so this is its own, not src/lightOrder.js): neighbours in space become
 * neighbours in index. Beside `lightOrder: 'given'` (`npm run profile -- --config
 * 'name={"order":"spatial","lightOrder":"given"}'`) it measures what the module's own order gives;
 * the benchmark's scenes keep their own order.
 * @template {{position: ArrayLike<number>}} L @param {L[]} lights @returns {L[]}
 */
export function spatialOrder(lights) {
  let x0 = Infinity, x1 = -Infinity, z0 = Infinity, z1 = -Infinity;
  for (const l of lights) { x0 = Math.min(x0, l.position[0]); x1 = Math.max(x1, l.position[0]); z0 = Math.min(z0, l.position[2]); z1 = Math.max(z1, l.position[2]); }
  const cell = (/** @type {number} */ v, /** @type {number} */ lo, /** @type {number} */ hi) => Math.min(1023, Math.floor((1024 * (v - lo)) / Math.max(hi - lo, 1e-9)));
  const key = (/** @type {L} */ l) => {
    const x = cell(l.position[0], x0, x1), z = cell(l.position[2], z0, z1);
    let k = 0;
    for (let b = 9; b >= 0; b--) k = k * 4 + ((x >> b) & 1) * 2 + ((z >> b) & 1);
    return k;
  };
  return lights.map((l, i) => ({ l, k: key(l), i })).sort((a, b) => a.k - b.k || a.i - b.i).map((e) => e.l);
}

/**
 * Lights, mesh, camera and material of one benchmark scene ('street' is the plaza from STREET_CAMERA;
 * 'boxes-N' the random box scene of seed N, with its own ranges).
 * @param {string} name
 * @param {number} n light count
 * @param {number | null} eps cut-off (range = sqrt(I / eps)); null keeps the scene's own ranges
 */
export function sceneDef(name, n, eps) {
  if (name === 'plaza' || name === 'street') {
    const e = eps ?? PLAZA_EPS;
    return { name, lights: plazaLights(n, { intensity: 1, range: Math.sqrt(1 / e) }), mesh: plazaMesh, camera: name === 'street' ? STREET_CAMERA : PLAZA_CAMERA, material: PLAZA_MATERIAL, eps: e };
  }
  if (name === 'indoor') {
    let lights = indoorLights(n);
    if (eps != null) lights = lights.map((l) => ({ ...l, range: Math.sqrt((l.intensity ?? 1) / eps) }));
    return { name, lights, mesh: indoorMesh, camera: INDOOR_CAMERA, material: PLAZA_MATERIAL, eps };
  }
  const boxes = /^boxes-(\d+)$/.exec(name);
  if (boxes) {
    const seed = Number(boxes[1]);
    let lights = boxesLights(seed, n);
    if (eps != null) lights = lights.map((l) => ({ ...l, range: Math.sqrt((l.intensity ?? 1) / eps) }));
    return { name, lights, mesh: () => boxesMesh(seed), camera: boxesCamera(seed), material: PLAZA_MATERIAL, eps };
  }
  throw new Error(`unknown scene ${name}`);
}

/**
 * View, projection and view-projection of a scene camera at an aspect ratio (column-major).
 * @param {{fovY: number, near: number, far: number, eye: readonly number[], target: readonly number[], up: readonly number[]}} c
 * @param {number} aspect
 */
export function cameraMatrices(c, aspect) {
  const view = mat4.lookAt(mat4.create(), /** @type {any} */ (c.eye), /** @type {any} */ (c.target), /** @type {any} */ (c.up));
  const projection = mat4.perspective(mat4.create(), c.fovY, aspect, c.near, c.far);
  const viewProj = mat4.multiply(mat4.create(), projection, view);
  return { view, projection, viewProj, eye: [...c.eye] };
}

/** The plaza boxes as {center, size}, for engines that build their own meshes. */
export { plazaBoxes } from '../../scenes/plaza.js';
