// Bench page "three.js + ours": the plaza of the three.js page (three.js r187 WebGLRenderer,
// MeshStandardMaterial, linear output, no tone mapping) lit by the module through its three.js
// adapter (webgl-clustered-lights/three): the lights are light records handed to
// clustered.setLights() once, the material is patched, and every frame is
// clustered.update(camera) + renderer.render(scene, camera). The grid is the case's (ours'
// head grid beside it). Variant {state: 'restore'} measures the exact restore against
// renderer.resetState() (the default) as the adapter's way of keeping three.js's state cache true.

import { ClusteredLights } from 'webgl-clustered-lights/three';
import { createEngine } from './engineCase.js';
import { plazaThree } from './three.js';

/** @param {HTMLCanvasElement} canvas @param {any} def @param {any} cfg */
async function setup(canvas, def, cfg) {
  const { renderer, scene, camera, shaderErrors, moveCamera, gl } = plazaThree(canvas, def);
  const state = cfg.variant?.state ?? 'reset';
  const clustered = new ClusteredLights(renderer, { // the case's grid (run.mjs spreads it into the case)
    maxLights: Math.max(1, def.lights.length), tileSize: cfg.tileSize, slices: cfg.slices, sliceNear: cfg.sliceNear ?? null,
    maxLightsPerCluster: cfg.capacity, maskFormat: cfg.maskFormat, gpuTimers: false, state,
  });
  clustered.setLights(def.lights);
  clustered.patch(scene);
  const render = () => { clustered.update(camera); renderer.render(scene, camera); };
  return {
    gl,
    ready() {
      render();
      if (shaderErrors.length) throw new Error(`the patched program failed to link: ${shaderErrors[0]}`);
    },
    render,
    moveCamera,
    lightsUsed: () => (shaderErrors.length ? 0 : clustered.lightCount),
    config: { renderer: 'WebGLRenderer + webgl-clustered-lights/three', state, maskFormat: clustered.maskFormat, grid: clustered.info.grid },
    dispose: () => { clustered.dispose(); renderer.dispose(); renderer.forceContextLoss(); },
  };
}

/** The three-ours method of a group. @param {any} cfg */
export const createThreeOurs = (cfg) => createEngine(cfg, (canvas, def) => setup(canvas, def, cfg), true);
