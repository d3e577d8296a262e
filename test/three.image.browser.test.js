// The three.js adapter's images (issue 14, "same image as three.js"):
//   1. 16 point + 8 spot lights: three.js's own forward rendering (the lights in the scene) and
//      the adapter's clustered rendering (the same lights converted, not in the scene) agree
//      within pixelmatch 0.1 on <= 0.2 % of the pixels: standard, physical (clearcoat, sheen),
//      instanced and transparent surfaces, three.js's ambient and shadow-casting directional
//      light beside them, ACES tone mapping and sRGB output; without and with MSAA; and for
//      Phong, Lambert and Toon materials;
//   2. beyond three.js's limit (4,096 and 16,384 plaza lights) the clustered image equals the
//      adapter's brute-force loop over every light pixel for pixel, with no warning or error
//      printed by three.js or the module;
//   3. lights that live on the GPU (a three.js DataTexture in the store layout) give the image of
//      the same lights set on the CPU.
import pixelmatch from 'pixelmatch';
import * as THREE from 'three';
import { afterEach, beforeEach, describe, expect, it } from 'vitest';
import { LIGHT_TEXELS, LIGHTS_PER_ROW, packLights } from 'webgl-clustered-lights';
import { ClusteredLights } from 'webgl-clustered-lights/three';
import { clusteredAndAll, freeRenderers, makeRenderer, plazaScene, readCanvas, yardLights, yardScene } from './helpers/threeScene.js';

const W = 128, H = 72;
afterEach(() => freeRenderers());
const TOLERANCE = { threshold: 0.1, maxFraction: 0.002 }; // the cross-engine suite's (test/engines/checks.mjs)

/** Pixels over pixelmatch's threshold, and the largest channel difference. @param {Uint8Array} a @param {Uint8Array} b */
function differ(a, b) {
  let maxDiff = 0, diffPixels = 0;
  for (let p = 0; p < a.length; p += 4) {
    const d = Math.max(Math.abs(a[p] - b[p]), Math.abs(a[p + 1] - b[p + 1]), Math.abs(a[p + 2] - b[p + 2]));
    if (d) diffPixels++;
    maxDiff = Math.max(maxDiff, d);
  }
  return { mismatched: pixelmatch(a, b, undefined, W, H, { threshold: TOLERANCE.threshold }), maxDiff, diffPixels };
}

/** Console warnings and errors while a test runs (three.js reports shader and texture-unit trouble there). */
/** @type {string[]} */ let printed = [];
const own = { warn: console.warn, error: console.error };
beforeEach(() => {
  printed = [];
  console.warn = (...a) => { printed.push(a.join(' ')); own.warn(...a); };
  console.error = (...a) => { printed.push(a.join(' ')); own.error(...a); };
});
afterEach(() => Object.assign(console, own));

/**
 * The yard rendered by three.js forward, then by the adapter; `swap` replaces the materials.
 * @param {{antialias?: boolean, swap?: (m: THREE.MeshStandardMaterial) => THREE.Material}} o
 */
function forwardAndClustered(o = {}) {
  const { renderer, gl, shaderErrors } = makeRenderer(W, H, o);
  const { scene, camera } = yardScene(W / H);
  if (o.swap) scene.traverse((/** @type {any} */ m) => { if (m.material) m.material = o.swap(m.material); });
  const lights = yardLights();
  for (const l of lights) scene.add(l, ...(l instanceof THREE.SpotLight ? [l.target] : []));
  renderer.render(scene, camera);
  const forward = readCanvas(renderer);
  for (const l of lights) scene.remove(l);
  renderer.render(scene, camera);
  const unlit = readCanvas(renderer); // three.js's own ambient and directional light only
  const clustered = new ClusteredLights(renderer, { maxLights: 64, tileSize: 16, slices: 16, checkErrors: true });
  clustered.setLights(lights);
  expect(clustered.patch(scene)).toBeGreaterThan(0);
  const { ours, all: brute } = clusteredAndAll(renderer, clustered, scene, camera);
  expect(shaderErrors).toEqual([]);
  return { renderer, gl, clustered, forward, unlit, ours, brute };
}

describe('three.js forward and the adapter give the same image', () => {
  for (const antialias of [false, true]) {
    it(`16 point + 8 spot lights on standard, physical, instanced and transparent surfaces${antialias ? ', MSAA' : ''}`, () => {
      const r = forwardAndClustered({ antialias });
      const vsForward = differ(r.ours, r.forward), lightsMatter = differ(r.unlit, r.forward);
      console.log(`[three] yard${antialias ? ' MSAA' : ''}: adapter vs three.js forward ${vsForward.mismatched}/${W * H} px over pixelmatch 0.1 ` +
        `(${vsForward.diffPixels} px differ at all, max ${vsForward.maxDiff}/255); the clustered lights change ${lightsMatter.mismatched} px`);
      expect(vsForward.mismatched).toBeLessThanOrEqual(Math.floor(TOLERANCE.maxFraction * W * H));
      expect(lightsMatter.mismatched).toBeGreaterThan(0.2 * W * H); // the 24 lights light a fifth of the image at least
      expect(differ(r.ours, r.brute).diffPixels).toBe(0); // and the lists drop none of them
      r.clustered.dispose();
      expect(r.gl.getError()).toBe(r.gl.NO_ERROR);
    });
  }

  for (const [name, Material] of /** @type {const} */ ([['Phong', THREE.MeshPhongMaterial], ['Lambert', THREE.MeshLambertMaterial], ['Toon', THREE.MeshToonMaterial]])) {
    it(`the same on Mesh${name}Material (its own RE_Direct)`, () => {
      const r = forwardAndClustered({ swap: (m) => new Material({ color: m.color, transparent: m.transparent, opacity: m.opacity }) });
      const d = differ(r.ours, r.forward);
      console.log(`[three] yard, Mesh${name}Material: ${d.mismatched} px over pixelmatch 0.1, max ${d.maxDiff}/255`);
      expect(d.mismatched).toBeLessThanOrEqual(Math.floor(TOLERANCE.maxFraction * W * H));
      expect(differ(r.unlit, r.forward).mismatched).toBeGreaterThan(0.2 * W * H);
      r.clustered.dispose();
      expect(r.gl.getError()).toBe(r.gl.NO_ERROR);
    });
  }
});

describe('beyond three.js\'s light limit: clustered equals the brute-force loop', () => {
  for (const n of [4096, 16384]) {
    it(`${n} plaza lights`, () => {
      const { renderer, gl, shaderErrors } = makeRenderer(W, H);
      renderer.toneMapping = THREE.NoToneMapping;
      const { scene, camera, lights } = plazaScene(W / H, n, { range: 3, intensity: 2 });
      const clustered = new ClusteredLights(renderer, { maxLights: n, tileSize: 16, slices: 24, checkErrors: true });
      clustered.setLights(lights);
      clustered.patch(scene);
      const { ours, all: brute } = clusteredAndAll(renderer, clustered, scene, camera);
      const d = differ(ours, brute);
      let lit = 0;
      for (let p = 0; p < ours.length; p += 4) if (ours[p] + ours[p + 1] + ours[p + 2] > 0) lit++;
      console.log(`[three] ${n} plaza lights: clustered vs brute force ${d.diffPixels} px differ (max ${d.maxDiff}), ${lit} of ${W * H} px lit`);
      expect(shaderErrors).toEqual([]);
      expect(printed).toEqual([]);
      expect(d.diffPixels).toBe(0);
      expect(lit).toBeGreaterThan(0.3 * W * H);
      clustered.dispose();
      expect(gl.getError()).toBe(gl.NO_ERROR);
    });
  }
});

describe('lights that live on the GPU', () => {
  it('a three.js DataTexture in the store layout gives the image of the same lights set on the CPU', () => {
    const { renderer, gl } = makeRenderer(W, H);
    const { scene, camera } = yardScene(W / H);
    const clustered = new ClusteredLights(renderer, { maxLights: 64, tileSize: 16, slices: 16, checkErrors: true });
    clustered.patch(scene);
    const lights = yardLights();
    clustered.setLights(lights);
    clustered.update(camera);
    renderer.render(scene, camera);
    const cpu = readCanvas(renderer);
    // 512 lights per row of 3 RGBA32F texels (README "Lights that live on the GPU").
    const width = LIGHTS_PER_ROW * LIGHT_TEXELS;
    const data = packLights(lights.map((_, i) => /** @type {any} */ (clustered.getLight(i))), new Float32Array(width * 4));
    const texture = new THREE.DataTexture(data, width, 1, THREE.RGBAFormat, THREE.FloatType);
    texture.needsUpdate = true;
    renderer.initTexture(texture); // three.js uploads it: the adapter finds its WebGLTexture
    clustered.useGpuLights({ texture, count: lights.length });
    clustered.update(camera);
    renderer.render(scene, camera);
    const gpu = readCanvas(renderer);
    expect(differ(gpu, cpu).diffPixels).toBe(0);
    clustered.dispose();
    texture.dispose();
    expect(gl.getError()).toBe(gl.NO_ERROR);
  });
});
