// The three.js adapter and three.js's GL state (issue 14, "the state"):
//   1. after update() ran the GPU passes, three.js's state cache is true: the frame equals the
//      same frame rendered without update(), pixel for pixel, with the same renderer.info counts,
//      in both hand-back modes ('reset': renderer.resetState(); 'restore': exact restore); and
//      the check can fail: the module's update() called directly (no hand-back) leaves the blend
//      function three.js believes in, and the transparent pane comes out wrong;
//   2. a render target set before update() stays the target;
//   3. a resize and a pixel-ratio change of the renderer are followed (the clustered image equals
//      the brute-force loop at the new size);
//   4. renderer.dispose() and clustered.dispose() in either order: nothing thrown, no GL error,
//      no GL object of the module's left, materials given back their own shaders.
import * as THREE from 'three';
import { afterEach, describe, expect, it } from 'vitest';
import { ClusteredLights, lightFromThree } from 'webgl-clustered-lights/three';
import { clusteredAndAll, freeRenderers, makeRenderer, readCanvas, yardLights, yardScene } from './helpers/threeScene.js';

const W = 128, H = 72;
afterEach(() => freeRenderers());
const OPTIONS = { maxLights: 64, tileSize: 16, slices: 16, checkErrors: true };

/** @param {Uint8Array} a @param {Uint8Array} b */
function diffPixels(a, b) {
  let n = 0;
  for (let p = 0; p < a.length; p += 4) if (a[p] !== b[p] || a[p + 1] !== b[p + 1] || a[p + 2] !== b[p + 2]) n++;
  return n;
}

/** renderer.info's counts of the last frame. @param {THREE.WebGLRenderer} r */
const counts = (r) => {
  const { frame, ...render } = r.info.render; // frame numbers every render: not a count of work
  return { ...render, programs: r.info.programs?.length, ...r.info.memory };
};

/** @param {'reset' | 'restore'} [state] */
function setup(state = 'reset') {
  const { renderer, gl } = makeRenderer(W, H);
  const { scene, camera } = yardScene(W / H);
  const lights = yardLights();
  const clustered = new ClusteredLights(renderer, { ...OPTIONS, state });
  clustered.setLights(lights);
  clustered.patch(scene);
  clustered.update(camera);
  renderer.render(scene, camera); // compiles; three.js's cache now holds the pane's blending
  return { renderer, gl, scene, camera, lights, clustered };
}

describe('three.js\'s state cache after update()', () => {
  for (const state of /** @type {const} */ (['reset', 'restore'])) {
    it(`state '${state}': the frame after update() equals the frame without it, with the same renderer.info counts`, () => {
      const { renderer, gl, scene, camera, lights, clustered } = setup(state);
      renderer.render(scene, camera);
      const without = readCanvas(renderer), infoWithout = counts(renderer);
      const skipped = clustered.info.framesSkipped;
      clustered.setLights(lights); // the same lights again: update() uploads and runs every pass
      clustered.update(camera);
      expect(clustered.info.framesSkipped).toBe(skipped); // the passes did run
      renderer.render(scene, camera);
      const withUpdate = readCanvas(renderer);
      expect(diffPixels(withUpdate, without)).toBe(0);
      expect(counts(renderer)).toEqual(infoWithout);
      expect(infoWithout.calls).toBeGreaterThan(10);
      clustered.dispose();
      expect(gl.getError()).toBe(gl.NO_ERROR);
    });
  }

  it('the check can fail: the module\'s own update() without the hand-back breaks the transparent pane', () => {
    const { renderer, gl, scene, camera, clustered } = setup();
    renderer.render(scene, camera);
    const right = readCanvas(renderer);
    clustered.core.setLights(yardLights().map((l) => lightFromThree(l))); // makes the passes run
    clustered.core.update({ view: camera.matrixWorldInverse.elements, projection: camera.projectionMatrix.elements, near: camera.near, far: camera.far });
    renderer.render(scene, camera);
    const wrong = readCanvas(renderer);
    const broken = diffPixels(wrong, right);
    console.log(`[three] core.update() without the hand-back: ${broken} of ${W * H} px differ (the pane drawn with blendFunc ONE, ZERO)`);
    expect(broken).toBeGreaterThan(100);
    clustered.dispose();
    expect(gl.getError()).toBe(gl.NO_ERROR);
  });

  it('a render target set before update() is still the one render() draws into', () => {
    const { renderer, gl, scene, camera, lights, clustered } = setup();
    const target = new THREE.WebGLRenderTarget(W, H);
    const read = () => { const px = new Uint8Array(W * H * 4); renderer.readRenderTargetPixels(target, 0, 0, W, H, px); return px; };
    renderer.setRenderTarget(target);
    renderer.render(scene, camera);
    const without = read();
    clustered.setLights(lights);
    clustered.update(camera);
    expect(renderer.getRenderTarget()).toBe(target);
    renderer.render(scene, camera);
    expect(diffPixels(read(), without)).toBe(0);
    renderer.setRenderTarget(null);
    target.dispose();
    clustered.dispose();
    expect(gl.getError()).toBe(gl.NO_ERROR);
  });
});

describe('resize and pixel ratio', () => {
  it('the grid follows renderer.setSize() and setPixelRatio(): clustered equals the brute-force loop at every size', () => {
    const { renderer, gl, scene, camera, clustered } = setup();
    for (const [w, h, ratio] of [[96, 54, 1], [96, 54, 1.5], [160, 90, 1]]) {
      renderer.setPixelRatio(ratio);
      renderer.setSize(w, h, false);
      camera.aspect = w / h;
      camera.updateProjectionMatrix();
      const { ours, all } = clusteredAndAll(renderer, clustered, scene, camera);
      const grid = /** @type {any} */ (clustered.info.grid);
      expect([grid.tilesX, grid.tilesY]).toEqual([Math.ceil(Math.floor(w * ratio) / 16), Math.ceil(Math.floor(h * ratio) / 16)]);
      expect(ours.length).toBe(Math.floor(w * ratio) * Math.floor(h * ratio) * 4);
      expect(diffPixels(ours, all)).toBe(0);
    }
    clustered.dispose();
    expect(gl.getError()).toBe(gl.NO_ERROR);
  });
});

describe('lightOrder through the adapter', () => {
  it("'given' and 'spatial' (the default) both give the brute-force loop's image; a bad value is named", () => {
    for (const lightOrder of /** @type {const} */ (['given', 'spatial'])) {
      const { renderer, gl } = makeRenderer(W, H);
      const { scene, camera } = yardScene(W / H);
      const clustered = new ClusteredLights(renderer, { ...OPTIONS, lightOrder });
      clustered.setLights(yardLights());
      const { ours, all } = clusteredAndAll(renderer, clustered, scene, camera);
      expect(diffPixels(ours, all)).toBe(0);
      clustered.dispose();
      expect(gl.getError()).toBe(gl.NO_ERROR);
    }
    const { renderer } = makeRenderer(W, H);
    expect(() => new ClusteredLights(renderer, { ...OPTIONS, lightOrder: /** @type {any} */ ('morton') })).toThrow(/lightOrder="morton", must be one of "spatial", "given"/);
  });
});

describe('dispose', () => {
  for (const order of ['clustered first', 'renderer first']) {
    it(`renderer.dispose() and clustered.dispose(), ${order}`, () => {
      const { renderer, gl, scene, camera, clustered } = setup();
      const core = clustered.core, materials = clustered.materials;
      expect(materials.length).toBe(5);
      expect(core.info.liveObjects).toBeGreaterThan(0);
      // the module's own textures, to see them deleted (after dispose() its info throws)
      const textures = core.textureUniforms.map((n) => core.uniforms[n]).filter((t) => t);
      expect(textures.length).toBeGreaterThan(0);
      expect(textures.every((t) => gl.isTexture(t))).toBe(true);
      if (order === 'renderer first') renderer.dispose();
      clustered.dispose();
      clustered.dispose(); // idempotent
      if (order === 'clustered first') renderer.dispose();
      expect(() => core.info).toThrow(/disposed/);
      expect(textures.filter((t) => gl.isTexture(t))).toEqual([]);
      for (const m of materials) expect(Object.prototype.hasOwnProperty.call(m, 'onBeforeCompile')).toBe(false);
      expect(() => clustered.update(camera)).toThrow(/disposed/);
      expect(gl.getError()).toBe(gl.NO_ERROR);
      // three.js renders on with its own shaders.
      if (order === 'clustered first') { renderer.render(scene, camera); expect(gl.getError()).toBe(gl.NO_ERROR); }
    });
  }
});
