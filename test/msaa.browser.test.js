// MSAA (the user guide's section): the forward pass drawn into a 4x multisampled renderbuffer and
// resolved. resize() takes the size in pixels, not samples; each fragment is shaded with the
// lists of the point it shades (the tile comes from its position), so the clustered image equals
// the brute-force image sample for sample. With depth-aware culling the depth must be a
// single-sample texture (cl.depthPrepass makes one; WebGL2 cannot read a multisampled one), and
// a sample of a surface that no pixel centre of its tile sees may then lose a light: measured,
// and held to the edge pixels (where the samples of a pixel see more than one surface). The
// depth is given with skipHidden: false (the guide's advice for MSAA, test/hidden.browser.test.js).
import { describe, expect, test } from 'vitest';
import { createClusteredLighting } from '../src/index.js';
import { plazaLights, plazaMesh } from '../scenes/plaza.js';
import { createSceneRenderer } from '../scenes/renderer.js';
import { camera, compareImages, makeContext, renderPixels } from './helpers/gpu.js';

const W = 96, H = 64, SAMPLES = 4;

/** A 4x MSAA colour + depth framebuffer and a single-sample one to resolve into. @param {WebGL2RenderingContext} gl */
function msaaTarget(gl) {
  const fb = gl.createFramebuffer(), resolved = gl.createFramebuffer();
  const colour = gl.createRenderbuffer(), depth = gl.createRenderbuffer(), plain = gl.createRenderbuffer();
  gl.bindRenderbuffer(gl.RENDERBUFFER, colour);
  gl.renderbufferStorageMultisample(gl.RENDERBUFFER, SAMPLES, gl.RGBA8, W, H);
  gl.bindRenderbuffer(gl.RENDERBUFFER, depth);
  gl.renderbufferStorageMultisample(gl.RENDERBUFFER, SAMPLES, gl.DEPTH_COMPONENT24, W, H);
  gl.bindRenderbuffer(gl.RENDERBUFFER, plain);
  gl.renderbufferStorage(gl.RENDERBUFFER, gl.RGBA8, W, H);
  gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
  gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, colour);
  gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, depth);
  expect(gl.checkFramebufferStatus(gl.FRAMEBUFFER)).toBe(gl.FRAMEBUFFER_COMPLETE);
  gl.bindFramebuffer(gl.FRAMEBUFFER, resolved);
  gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, plain);
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  gl.bindRenderbuffer(gl.RENDERBUFFER, null);
  return {
    /** Draw into the samples, resolve, read back RGBA8. @param {() => void} draw */
    render(draw) {
      gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
      gl.viewport(0, 0, W, H);
      gl.clearColor(0, 0, 0, 1);
      gl.enable(gl.DEPTH_TEST);
      gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
      draw();
      gl.disable(gl.DEPTH_TEST);
      gl.bindFramebuffer(gl.READ_FRAMEBUFFER, fb);
      gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, resolved);
      gl.blitFramebuffer(0, 0, W, H, 0, 0, W, H, gl.COLOR_BUFFER_BIT, gl.NEAREST);
      gl.bindFramebuffer(gl.FRAMEBUFFER, resolved);
      const px = new Uint8Array(W * H * 4);
      gl.readPixels(0, 0, W, H, gl.RGBA, gl.UNSIGNED_BYTE, px);
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      return px;
    },
    dispose() {
      for (const f of [fb, resolved]) gl.deleteFramebuffer(f);
      for (const r of [colour, depth, plain]) gl.deleteRenderbuffer(r);
    },
  };
}

/** Pixels whose colour differs between two images. */
function differing(a, b) {
  const out = [];
  for (let p = 0; p < W * H; p++) if (a[4 * p] !== b[4 * p] || a[4 * p + 1] !== b[4 * p + 1] || a[4 * p + 2] !== b[4 * p + 2]) out.push(p);
  return out;
}

describe('MSAA', () => {
  test.each([['off'], ['behind'], ['range']])('depthCulling "%s": the resolved clustered image against the resolved brute-force image', (depthCulling) => {
    const { gl } = makeContext(W, H);
    expect(gl.getParameter(gl.MAX_SAMPLES)).toBeGreaterThanOrEqual(SAMPLES);
    const cam = camera({ eye: [0.3, 1.6, 48], target: [0.3, 1.2, 0], aspect: W / H }); // a deep street: many edges at many depths
    const cl = createClusteredLighting(gl, { maxLights: 2048, tileSize: 16, slices: 16, depthCulling, checkErrors: true });
    cl.setLights(plazaLights(2048));
    cl.resize(W, H); // the size in pixels: samples do not change gl_FragCoord units
    const r = createSceneRenderer(gl, cl, plazaMesh());
    // single-sample, same size; skipHidden false, as the guide says for MSAA: the canvas is not
    // antialiased, so depthPrepass() would give fragments behind their pixel centre's depth no
    // light, and a sample of theirs on an edge can be visible (measured with it: 145 of 6,144
    // pixels differ, all of them edge pixels, by up to 75/255)
    const depth = depthCulling === 'off' ? null : cl.depthPrepass(r.drawDepth(cam.viewProj), { skipHidden: false });
    cl.update({ view: cam.view, projection: cam.projection, depth });
    const target = msaaTarget(gl);
    const frame = (mode) => target.render(() => r.draw({ viewProj: cam.viewProj, eye: cam.eye, mode, alpha: 0.5 }));
    const clustered = frame(0), brute = frame(1);
    // Edge pixels: where the samples see more than one surface, the resolved brute-force image
    // differs from the single-sample one (elsewhere every sample holds the pixel centre's colour).
    const edges = new Set(differing(brute, renderPixels(gl, r, { viewProj: cam.viewProj, eye: cam.eye, mode: 1, alpha: 0.5 })));
    const cmp = compareImages(clustered, brute), diff = differing(clustered, brute);
    console.log(`MSAA ${SAMPLES}x, depthCulling "${depthCulling}": ${diff.length} of ${W * H} pixels differ from brute force (max ${cmp.maxDiff}/255), ` +
      `${diff.filter((p) => edges.has(p)).length} of them among the ${edges.size} edge pixels; lit ${(100 * cmp.litFraction).toFixed(1)} %`);
    expect(edges.size, 'the scene has multisampled edges').toBeGreaterThan(100);
    expect(cmp.litFraction).toBeGreaterThan(0.2);
    if (depthCulling === 'off') expect(diff).toEqual([]); // exact: every sample shaded with the lists of its own point
    // A single-sample depth sees one surface per pixel: a sample of another surface on an edge
    // pixel may lose a light that only reaches it. Never more than that.
    else expect(diff.filter((p) => !edges.has(p))).toEqual([]);
    expect(gl.getError()).toBe(gl.NO_ERROR);
    target.dispose(); r.dispose(); cl.dispose();
  });
});
