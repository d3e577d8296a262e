// Hidden fragments (glsl/tiles.glsl clHidden): where update()'s depth may be read while shading
// (its skipHidden, true for depthPrepass()'s depth without MSAA), a fragment behind the depth of
// its own pixel is never seen, and the forward chunk gives it no light without walking its list.
// Checked here: such fragments walk nothing while every other fragment walks exactly what it
// walks without the skip; the image equals brute force in either draw order; your own depth
// texture, attached to the framebuffer you shade into, is not read by default (reading it would
// be a feedback loop, and is with skipHidden: true); the defaults and the checks of the option.
import { afterAll, describe, expect, test } from 'vitest';
import { createClusteredLighting } from '../src/index.js';
import { addWall, emptyMesh } from '../scenes/geometry.js';
import { createSceneRenderer } from '../scenes/renderer.js';
import { camera, compareImages, freeContexts, makeContext, renderPixels, walkedImage } from './helpers/gpu.js';

const W = 96, H = 64;
afterAll(freeContexts);

// A far wall across the whole view (z = -5) and a near one over its left part (z = 5), both
// facing the eye; lights in front of each, so that the far wall's hidden part has lights to walk.
const far = () => addWall(emptyMesh(), [0, 2, -5], 80, 40, [0, 0, 1]);
const near = () => addWall(emptyMesh(), [-10, 2, 5], 24, 40, [0, 0, 1]);
const cam = camera({ eye: [0, 2, 20], target: [0, 2, 0], aspect: W / H });
const lights = [];
for (let i = 0; i < 240; i++) {
  const x = -24 + (i % 24) * 2, y = -3 + Math.floor(i / 24 % 5) * 2.5, z = i < 120 ? -3 : 7;
  lights.push({ type: /** @type {const} */ ('point'), position: [x, y, z], color: [1, 0.8, 0.6], intensity: 2, range: 5 });
}
/** @param {...{position: number[], normal: number[]}} ms */
const join = (...ms) => ({ position: ms.flatMap((m) => m.position), normal: ms.flatMap((m) => m.normal) });

/** @param {WebGL2RenderingContext} gl @param {object} [o] */
function lighting(gl, o = {}) {
  const cl = createClusteredLighting(gl, { maxLights: 256, checkErrors: true, ...o });
  cl.setLights(lights);
  cl.resize(W, H);
  return cl;
}

/**
 * Lights walked per pixel by the fragments of `mesh`, drawn without depth testing (every
 * fragment lands, hidden or not); -1 where none did.
 * @param {WebGL2RenderingContext} gl @param {any} cl @param {{position: number[], normal: number[]}} mesh @param {{viewProj: any}} c
 */
function walked(gl, cl, mesh, c = cam) {
  const out = walkedImage(gl, cl, mesh, c.viewProj, W, H, { depthTest: false, empty: -1 });
  return Float32Array.from({ length: W * H }, (_, i) => out[4 * i]);
}

// Reversed depth without clip control: z_ndc negated (near at depth 1, far at 0, p23 > 0), drawn
// with GREATER (depthPrepass's reversed), so that clHidden takes the far side of a depth value
// the other way (glsl/tiles.glsl clViewDepthFar).
const flipZ = (/** @type {Float32Array} */ m) => m.map((v, k) => (k % 4 === 2 ? -v : v));
const reversedCam = { ...cam, projection: flipZ(cam.projection), viewProj: flipZ(cam.viewProj) };

describe('fragments hidden behind the depth of their pixel', () => {
  test.each([['standard depth', cam, false], ['reversed depth', reversedCam, true]])('%s: walk nothing; every other fragment walks what it walks without the skip', (_, cam, reversed) => {
    const { gl } = makeContext(W, H);
    const cl = lighting(gl);
    const scene = join(far(), near());
    const r = createSceneRenderer(gl, cl, scene);
    const depth = /** @type {any} */ (cl.depthPrepass(r.drawDepth(cam.viewProj), { reversed }));
    expect(depth.skipHidden).toBe(true); // the default on a canvas without antialias
    const nf = reversed ? { near: 0.1, far: 200 } : {}; // (not readable from a reversed matrix: given)
    cl.update({ view: cam.view, projection: cam.projection, ...nf, depth });
    const farOn = walked(gl, cl, far(), cam), nearOn = walked(gl, cl, near(), cam);
    cl.update({ view: cam.view, projection: cam.projection, ...nf, depth: { ...depth, skipHidden: false } });
    const farOff = walked(gl, cl, far(), cam), nearOff = walked(gl, cl, near(), cam);
    let hidden = 0, hiddenOff = 0, shown = 0, shownSame = 0, skipped = 0;
    for (let i = 0; i < W * H; i++) {
      expect(farOff[i]).toBeGreaterThanOrEqual(0); // the far wall covers every pixel
      const behind = nearOff[i] >= 0; // the near wall covers this pixel: the far wall is hidden here
      if (behind) {
        hidden++;
        hiddenOff += farOff[i];
        if (farOn[i] === 0) skipped++;
        expect(nearOn[i]).toBe(nearOff[i]); // the visible surface walks the same list
      } else {
        shown++;
        if (farOn[i] === farOff[i]) shownSame++;
      }
    }
    console.log(`${reversed ? 'reversed' : 'standard'}: ${hidden} far-wall fragments behind the near wall walk ${(hiddenOff / hidden).toFixed(2)} lights each without the skip, ` +
      `${skipped} of them nothing with it; ${shownSame} of ${shown} visible far-wall fragments walk the same`);
    expect(hidden).toBeGreaterThan(W * H / 5);
    expect(shown).toBeGreaterThan(W * H / 5);
    expect(hiddenOff / hidden).toBeGreaterThan(1); // not vacuous: without the skip they have lights to walk
    expect(skipped).toBe(hidden);
    expect(shownSame).toBe(shown);
    expect(gl.getError()).toBe(gl.NO_ERROR);
    r.dispose(); cl.dispose();
  });

  test.each([['far wall first', () => join(far(), near())], ['near wall first', () => join(near(), far())]])(
    '%s: the image equals brute force (hidden fragments drawn over, or failing the depth test)', (_, scene) => {
      const { gl } = makeContext(W, H);
      const cl = lighting(gl);
      const r = createSceneRenderer(gl, cl, scene());
      cl.update({ view: cam.view, projection: cam.projection, depth: cl.depthPrepass(r.drawDepth(cam.viewProj)) });
      const a = renderPixels(gl, r, { viewProj: cam.viewProj, eye: cam.eye, mode: 0 });
      const b = renderPixels(gl, r, { viewProj: cam.viewProj, eye: cam.eye, mode: 1 });
      const cmp = compareImages(a, b);
      expect(cmp.diffPixels).toBe(0);
      expect(cmp.litFraction).toBeGreaterThan(0.3);
      expect(gl.getError()).toBe(gl.NO_ERROR);
      r.dispose(); cl.dispose();
    });

  test('your own depth texture, attached where you shade: not read by default (no feedback loop)', () => {
    const { gl } = makeContext(W, H);
    const cl = lighting(gl);
    const r = createSceneRenderer(gl, cl, join(far(), near()));
    const color = gl.createTexture(), depthTex = gl.createTexture(), fb = gl.createFramebuffer();
    gl.bindTexture(gl.TEXTURE_2D, color);
    gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA8, W, H);
    gl.bindTexture(gl.TEXTURE_2D, depthTex);
    gl.texStorage2D(gl.TEXTURE_2D, 1, gl.DEPTH_COMPONENT24, W, H);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    gl.bindTexture(gl.TEXTURE_2D, null);
    gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, color, 0);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.TEXTURE_2D, depthTex, 0);
    expect(gl.checkFramebufferStatus(gl.FRAMEBUFFER)).toBe(gl.FRAMEBUFFER_COMPLETE);
    gl.viewport(0, 0, W, H);
    // your pre-pass into your own framebuffer, then the forward pass on top of its depth
    gl.enable(gl.DEPTH_TEST);
    gl.depthFunc(gl.LESS);
    gl.colorMask(false, false, false, false);
    gl.clear(gl.DEPTH_BUFFER_BIT);
    r.drawDepth(cam.viewProj)(gl);
    gl.colorMask(true, true, true, true);
    const shade = (/** @type {number} */ mode) => {
      gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
      gl.depthFunc(gl.LEQUAL);
      gl.depthMask(false);
      gl.clearColor(0, 0, 0, 1);
      gl.clear(gl.COLOR_BUFFER_BIT);
      r.draw({ viewProj: cam.viewProj, eye: cam.eye, mode });
      const px = new Uint8Array(W * H * 4);
      gl.readPixels(0, 0, W, H, gl.RGBA, gl.UNSIGNED_BYTE, px);
      gl.depthMask(true);
      gl.depthFunc(gl.LESS);
      return px;
    };
    cl.update({ view: cam.view, projection: cam.projection, depth: { texture: depthTex, bits: 24 } });
    const a = shade(0);
    expect(gl.getError()).toBe(gl.NO_ERROR);
    const b = shade(1);
    const cmp = compareImages(a, b);
    expect(cmp.diffPixels).toBe(0);
    expect(cmp.litFraction).toBeGreaterThan(0.3);
    // Saying skipHidden: true for it makes the forward draw sample the texture it tests against:
    // WebGL refuses the draw (the reason the default is false for a depth of yours).
    cl.update({ view: cam.view, projection: cam.projection, depth: { texture: depthTex, bits: 24, skipHidden: true } });
    shade(0);
    expect(gl.getError()).toBe(gl.INVALID_OPERATION);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    r.dispose(); cl.dispose();
  });

  test('defaults and checks: depthPrepass says skipHidden unless the canvas is antialiased; bad values are named', () => {
    const { gl } = makeContext(W, H);
    const cl = lighting(gl);
    const r = createSceneRenderer(gl, cl, far());
    expect(/** @type {any} */ (cl.depthPrepass(r.drawDepth(cam.viewProj))).skipHidden).toBe(true);
    expect(/** @type {any} */ (cl.depthPrepass(r.drawDepth(cam.viewProj), { skipHidden: false })).skipHidden).toBe(false);
    expect(() => cl.depthPrepass(r.drawDepth(cam.viewProj), { skipHidden: 'yes' })).toThrow(/depthPrepass skipHidden="yes", must be true or false/);
    expect(() => cl.depthPrepass(r.drawDepth(cam.viewProj), { reversed: 1 })).toThrow(/depthPrepass reversed=1, must be true or false/);
    expect(() => cl.depthPrepass(r.drawDepth(cam.viewProj), { hidden: true })).toThrow(/unknown option "hidden", allowed: reversed, skipHidden/);
    const depth = /** @type {any} */ (cl.depthPrepass(r.drawDepth(cam.viewProj)));
    cl.update({ view: cam.view, projection: cam.projection, depth });
    const before = Array.from(/** @type {any} */ (cl.uniforms).clDepthParams);
    expect(before[3]).toBe(1); // the chunk reads this frame's depth
    expect(() => cl.update({ view: cam.view, projection: cam.projection, depth: { ...depth, skipHidden: 1 } })).toThrow(/camera.depth.skipHidden=1, must be true or false/);
    expect(Array.from(/** @type {any} */ (cl.uniforms).clDepthParams)).toEqual(before); // the rejected call changed nothing
    expect(gl.getError()).toBe(gl.NO_ERROR);
    r.dispose(); cl.dispose();

    const canvas = document.createElement('canvas');
    canvas.width = W; canvas.height = H;
    const aa = /** @type {WebGL2RenderingContext} */ (canvas.getContext('webgl2', { antialias: true }));
    const cla = lighting(aa), ra = createSceneRenderer(aa, cla, far());
    expect(/** @type {any} */ (cla.depthPrepass(ra.drawDepth(cam.viewProj))).skipHidden).toBe(aa.getContextAttributes()?.antialias === true ? false : true);
    expect(aa.getError()).toBe(aa.NO_ERROR);
    ra.dispose(); cla.dispose();
    aa.getExtension('WEBGL_lose_context')?.loseContext();
  });
});
