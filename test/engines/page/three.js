// The engine page's three.js scenes (test/engines/scenes.js, `three: {...}`): the yard of
// test/helpers/threeScene.js (16 point + 8 spot lights on standard, physical, instanced and
// transparent surfaces, three.js's ambient and shadowed directional light, ACES, sRGB) rendered
// three times in one WebGLRenderer: by three.js forward (the lights in the scene), by the
// adapter (webgl-clustered-lights/three, from dist/) walking its clustered lists, and by the
// adapter's brute-force loop. It returns what main.js's scenes return (clustered, brute force,
// the lists read back and culled again on the CPU, NaN/Inf pixels) plus three.js's own image
// (`forward`), which the checks hold to the golden tolerance.

import * as THREE from 'three';
import { compareLists, makeGrid, referenceCull, viewLights } from 'webgl-clustered-lights/reference';
import { ClusteredLights } from 'webgl-clustered-lights/three';
import { clusteredAndAll, freeRenderers, makeRenderer, readCanvas, yardLights, yardScene } from '../../helpers/threeScene.js';
import { nonFiniteMask } from './finite.js';

/**
 * Non-finite pixels of the adapter's render into a float target (three.js applies no tone
 * mapping there, so the linear values are what the lighting made): a mask, top row first.
 * @param {THREE.WebGLRenderer} renderer @param {THREE.Scene} scene @param {THREE.Camera} camera @param {number} w @param {number} h
 * @param {(u8: Uint8Array) => string} toB64
 */
function nonFinite(renderer, scene, camera, w, h, toB64) {
  const target = new THREE.WebGLRenderTarget(w, h, { type: THREE.FloatType });
  renderer.setRenderTarget(target);
  renderer.render(scene, camera);
  const px = new Float32Array(w * h * 4);
  renderer.readRenderTargetPixels(target, 0, 0, w, h, px);
  renderer.setRenderTarget(null);
  target.dispose();
  const { count, mask } = nonFiniteMask(px, w, h);
  return { count, mask: toB64(mask) };
}

/**
 * @param {{name: string, three: {width: number, height: number, options: Record<string, any>}}} def
 * @param {(u8: Uint8Array) => string} toB64
 */
export async function threeScene(def, toB64) {
  const { width: w, height: h, options } = def.three;
  const made = makeRenderer(w, h);
  const { renderer, gl } = made;
  /** @type {Record<string, boolean>} */ const requested = {};
  const own = gl.getExtension.bind(gl);
  gl.getExtension = /** @type {any} */ ((/** @type {string} */ name) => { const e = own(name); requested[name] = !!e; return e; });
  try {
    const { scene, camera } = yardScene(w / h);
    const lights = yardLights();
    for (const l of lights) scene.add(l, ...(l instanceof THREE.SpotLight ? [l.target] : []));
    renderer.render(scene, camera);
    const forward = readCanvas(renderer);
    for (const l of lights) scene.remove(l);
    const clustered = new ClusteredLights(renderer, { ...options, checkErrors: true });
    clustered.setLights(lights);
    clustered.patch(scene);
    clustered.update(camera);
    const notFinite = nonFinite(renderer, scene, camera, w, h, toB64);
    const { ours: image, all: brute } = clusteredAndAll(renderer, clustered, scene, camera);
    const got = await clustered.readClusters();
    const grid = /** @type {any} */ (clustered.info.grid);
    const g = makeGrid({ width: w, height: h, tileSize: grid.tileSize, slices: grid.slices, near: camera.near, far: camera.far, sliceNear: options.sliceNear ?? null, projection: camera.projectionMatrix.elements });
    const ref = referenceCull(g, viewLights(camera.matrixWorldInverse.elements, clustered.core.packedLights, lights.length));
    const out = {
      name: def.name, width: w, height: h, lights: lights.length, maskFormat: clustered.maskFormat, capacity: clustered.capacity,
      grid, expectOverflow: false, stats: got.stats, lists: compareLists(ref, { ...got, capacity: clustered.capacity }),
      clustered: toB64(image), brute: toB64(brute), forward: toB64(forward), nonFinite: notFinite, extensionsRequested: { ...requested },
      shaderErrors: made.shaderErrors,
    };
    clustered.dispose();
    return { ...out, glError: gl.getError() };
  } finally {
    freeRenderers(); // renderer.dispose() and the context lost
  }
}
