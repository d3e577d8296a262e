// Context loss and restore with the three.js adapter (issue 14): while the context is lost,
// update() and render() do nothing and throw nothing; on restore three.js rebuilds its programs
// (the patched materials are compiled again through onBeforeCompile) and the module rebuilds
// its GPU state from the CPU side, and the frame after restore equals the frame before, pixel
// for pixel, in both hand-back modes. GPU lights given as a three.js texture are followed to the
// WebGLTexture three.js re-creates.
import * as THREE from 'three';
import { afterEach, describe, expect, it } from 'vitest';
import { LIGHT_TEXELS, LIGHTS_PER_ROW, packLights } from 'webgl-clustered-lights';
import { ClusteredLights, lightFromThree } from 'webgl-clustered-lights/three';
import { freeRenderers, makeRenderer, readCanvas, yardLights, yardScene } from './helpers/threeScene.js';

const W = 128, H = 72;
afterEach(() => freeRenderers());

/** @param {Uint8Array} a @param {Uint8Array} b */
function diffPixels(a, b) {
  let n = 0;
  for (let p = 0; p < a.length; p += 4) if (a[p] !== b[p] || a[p + 1] !== b[p + 1] || a[p + 2] !== b[p + 2]) n++;
  return n;
}

/** Resolve at the next event of `type` on `target`, after every listener of it ran. @param {EventTarget} target @param {string} type */
const next = (target, type) => new Promise((resolve) => target.addEventListener(type, () => setTimeout(resolve, 0), { once: true }));

/**
 * Lose the context, check that nothing throws while it is lost, restore it.
 * @param {ReturnType<typeof makeRenderer>} made @param {() => void} frame
 */
async function loseAndRestore(made, frame) {
  const ext = /** @type {WEBGL_lose_context} */ (made.gl.getExtension('WEBGL_lose_context'));
  const lost = next(made.canvas, 'webglcontextlost');
  ext.loseContext();
  await lost;
  expect(made.gl.isContextLost()).toBe(true);
  frame(); // update() and render() while lost: no pass, no draw, no exception
  const restored = next(made.canvas, 'webglcontextrestored');
  ext.restoreContext();
  await restored;
  expect(made.gl.isContextLost()).toBe(false);
  made.gl.getError(); // the loss itself is reported once (CONTEXT_LOST_WEBGL)
}

describe('context loss and restore through the adapter', () => {
  for (const state of /** @type {const} */ (['reset', 'restore'])) {
    it(`state '${state}': the frame after restore equals the frame before`, async () => {
      const made = makeRenderer(W, H);
      const { renderer, gl } = made;
      const { scene, camera } = yardScene(W / H);
      const clustered = new ClusteredLights(renderer, { maxLights: 64, tileSize: 16, slices: 16, checkErrors: true, state });
      clustered.setLights(yardLights());
      clustered.patch(scene);
      const frame = () => { clustered.update(camera); renderer.render(scene, camera); };
      frame();
      const before = readCanvas(renderer);
      await loseAndRestore(made, frame);
      expect(clustered.contextLost).toBe(false);
      frame();
      const after = readCanvas(renderer);
      expect(diffPixels(after, before)).toBe(0);
      expect(made.shaderErrors).toEqual([]);
      clustered.setLoop('all'); // and the lists made after the restore drop no light
      renderer.render(scene, camera);
      expect(diffPixels(readCanvas(renderer), before)).toBe(0);
      clustered.dispose();
      expect(gl.getError()).toBe(gl.NO_ERROR);
    });
  }

  it('GPU lights in a three.js texture are handed over again after the restore', async () => {
    const made = makeRenderer(W, H);
    const { renderer, gl } = made;
    const { scene, camera } = yardScene(W / H);
    const clustered = new ClusteredLights(renderer, { maxLights: 64, tileSize: 16, slices: 16, checkErrors: true });
    clustered.patch(scene);
    const width = LIGHTS_PER_ROW * LIGHT_TEXELS;
    const data = packLights(yardLights().map((l) => lightFromThree(l)), new Float32Array(width * 4));
    const texture = new THREE.DataTexture(data, width, 1, THREE.RGBAFormat, THREE.FloatType);
    texture.needsUpdate = true;
    renderer.initTexture(texture);
    clustered.useGpuLights({ texture, count: 24 });
    const frame = () => { clustered.update(camera); renderer.render(scene, camera); };
    frame();
    const before = readCanvas(renderer);
    await loseAndRestore(made, frame);
    renderer.initTexture(texture); // three.js uploads it again into a new WebGLTexture
    frame();
    expect(diffPixels(readCanvas(renderer), before)).toBe(0);
    clustered.dispose();
    expect(gl.getError()).toBe(gl.NO_ERROR);
    // Not texture.dispose(): three.js's listener from before the loss would delete the lost
    // context's WebGLTexture (INVALID_OPERATION, measured; three.js's, not the adapter's).
  });
});
