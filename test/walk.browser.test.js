// CL_FOR_EACH_LIGHT (glsl/clustered.glsl), the walk clShade and the three.js adapter run, against
// the clBegin/clNext cursor: per fragment the same lights in the same order, read back exactly
// (count, an order-sensitive hash, the sum of the places), on the record walk, the mask walk
// (clusters over a small capacity, glass in front of the pre-pass's depth), hidden fragments,
// and the variant without the mask walk (createForwardProgram, every light where no list serves).
import { afterAll, describe, expect, test } from 'vitest';
import * as twgl from 'twgl.js';
import { createClusteredLighting } from '../src/index.js';
import { addWall, emptyMesh } from '../scenes/geometry.js';
import { PLAZA_CAMERA, plazaLights, plazaMesh } from '../scenes/plaza.js';
import { SCENE_VERT, createSceneRenderer } from '../scenes/renderer.js';
import { camera, disposeTarget, freeContexts, makeContext } from './helpers/gpu.js';

const W = 96, H = 54;
afterAll(freeContexts);

/**
 * A fragment shader that walks the fragment's lights and writes (count, hash of the sequence,
 * sum of the places, flags: 1 the cursor walks the masks, 2 the fragment is hidden).
 * @param {string} chunk cl.glsl, or `#include "clustered"` for createForwardProgram @param {'macro' | 'cursor'} how
 */
const walkFragment = (chunk, how) => `#version 300 es
precision highp float;
${chunk}
in vec3 vPos;
in vec3 vNormal;
out uvec4 outWalk;
void main() {
  uint n = 0u, h = 2166136261u, sum = 0u;
  ClCursor c = clBegin(gl_FragCoord.xy, vPos);
  ${how === 'macro'
    ? 'CL_FOR_EACH_LIGHT(gl_FragCoord.xy, vPos, i, n++; h = (h ^ uint(i)) * 16777619u; sum += uint(i);)'
    : 'while (clNext(c)) { n++; h = (h ^ uint(c.light)) * 16777619u; sum += uint(c.light); }'}
  outWalk = uvec4(n, h, sum, (c.overflow ? 1u : 0u) | (clCellOf(gl_FragCoord.xy, vPos).hidden ? 2u : 0u));
}`;

/**
 * Draw `mesh` with each walk into an RGBA32UI target and read both back.
 * @param {WebGL2RenderingContext} gl @param {any} cl @param {{position: number[], normal: number[]}} mesh
 * @param {ArrayLike<number>} viewProj @param {boolean} depthTest false: every fragment lands (the last drawn wins)
 * @param {boolean} [variants] the programs through cl.createForwardProgram (its leanest variant for the last update())
 */
function walks(gl, cl, mesh, viewProj, depthTest, variants = false) {
  const fbi = twgl.createFramebufferInfo(gl, [
    { internalFormat: gl.RGBA32UI, format: gl.RGBA_INTEGER, type: gl.UNSIGNED_INT, minMag: gl.NEAREST },
    /** @type {any} */ ({ format: gl.DEPTH_STENCIL, attachmentPoint: gl.DEPTH_STENCIL_ATTACHMENT }),
  ], W, H);
  const buffers = twgl.createBufferInfoFromArrays(gl, { position: mesh.position, normal: mesh.normal });
  /** @type {Record<string, Uint32Array>} */ const out = {};
  for (const how of /** @type {const} */ (['macro', 'cursor'])) {
    const fp = variants ? cl.createForwardProgram(SCENE_VERT, walkFragment('#include "clustered"', how), { name: `walk-${how}` }) : null;
    if (fp) expect(fp.variant.overflow).toBe(false); // the variant without the mask walk
    const p = fp ? fp.programInfo : twgl.createProgramInfo(gl, [SCENE_VERT, walkFragment(cl.glsl, how)], { errorCallback: (m) => { throw new Error(m); } });
    gl.viewport(0, 0, W, H);
    gl.clearBufferuiv(gl.COLOR, 0, [0xFFFFFFFF, 0, 0, 0]);
    gl.clear(gl.DEPTH_BUFFER_BIT);
    if (depthTest) gl.enable(gl.DEPTH_TEST); else gl.disable(gl.DEPTH_TEST);
    gl.useProgram(p.program);
    twgl.setBuffersAndAttributes(gl, p, buffers);
    cl.setUniforms(p);
    twgl.setUniforms(p, { uViewProj: viewProj });
    twgl.drawBufferInfo(gl, buffers);
    out[how] = new Uint32Array(W * H * 4);
    gl.readPixels(0, 0, W, H, gl.RGBA_INTEGER, gl.UNSIGNED_INT, out[how]);
    if (fp) fp.dispose(); else gl.deleteProgram(p.program);
  }
  disposeTarget(gl, fbi, buffers);
  return out;
}

/**
 * Pixels where the two walks differ, pixels with a fragment, lights walked, fragments on the mask
 * walk, hidden fragments and hidden fragments that walked a light.
 * @param {Record<string, Uint32Array>} w
 */
function compare(w) {
  let differ = 0, fragments = 0, lights = 0, masks = 0, hidden = 0, hiddenLit = 0;
  for (let i = 0; i < W * H; i++) {
    if (w.cursor[4 * i] === 0xFFFFFFFF) continue;
    fragments++;
    lights += w.cursor[4 * i];
    if (w.cursor[4 * i + 3] & 1) masks++;
    if (w.cursor[4 * i + 3] & 2) { hidden++; if (w.cursor[4 * i] || w.macro[4 * i]) hiddenLit++; }
    for (let k = 0; k < 4; k++) if (w.macro[4 * i + k] !== w.cursor[4 * i + k]) { differ++; break; }
  }
  return { differ, fragments, lights, masks, hidden, hiddenLit };
}

describe('CL_FOR_EACH_LIGHT walks what clBegin/clNext walk', () => {
  const cam = camera({ ...PLAZA_CAMERA, aspect: W / H });
  // Two panes over the plaza and one 8 m from the eye, in front of every depth of its tiles even
  // where the variant without the mask walk widens them (src/frame.js DEPTH_WIDEN)
  const glass = () => addWall(addWall(addWall(emptyMesh(), [0, 2, 24], 10, 4, [0, 0, 1]), [3, 1.5, 18], 6, 3, [0, 0, 1]), [0, 9, 32], 4, 2, [0, 0, 1]);

  test.each([
    ['no depth, automatic capacity (its first frame overflows some clusters)', 1024, {}, false, false],
    ['no depth, capacity 4 (clusters over it walk the masks)', 1024, { maxLightsPerCluster: 4 }, false, false],
    ['no depth, 283 lights in 3 float mask words (no occupancy pass: the walk takes every word), capacity 4', 283, { maxLightsPerCluster: 4, maskFormat: 'float' }, false, false],
    ['depth pre-pass, glass in front of it (no list: the masks), hidden fragments, capacity 8', 1024, { maxLightsPerCluster: 8 }, true, false],
    ['the variant without the mask walk (64 lights, capacity 64: every light where no list serves)', 64, { maxLightsPerCluster: 64 }, true, true],
    ['the variant without the mask walk, clusters over the capacity (200 lights, capacity 4: every light there)', 200, { maxLightsPerCluster: 4 }, false, true],
  ])('%s: the same lights in the same order at every fragment', (_, n, options, prepass, variants) => {
    const { gl } = makeContext(W, H);
    const cl = createClusteredLighting(gl, { maxLights: 1024, checkErrors: true, ...options });
    const r = createSceneRenderer(gl, cl, plazaMesh());
    try {
      cl.setLights(plazaLights(n));
      cl.resize(W, H);
      const depth = prepass ? cl.depthPrepass(r.drawDepth(cam.viewProj)) : undefined;
      cl.update({ view: cam.view, projection: cam.projection, depth });
      const plaza = compare(walks(gl, cl, plazaMesh(), cam.viewProj, true, variants));
      const hiddenToo = compare(walks(gl, cl, plazaMesh(), cam.viewProj, false, variants)); // every fragment lands, hidden ones too
      const panes = compare(walks(gl, cl, glass(), cam.viewProj, false, variants));
      console.log(`walk: ${JSON.stringify({ plaza, hiddenToo, panes })}`);
      for (const c of [plaza, hiddenToo, panes]) expect(c.differ).toBe(0);
      expect(plaza.fragments).toBeGreaterThan(W * H / 3);
      expect(plaza.lights).toBeGreaterThan(plaza.fragments / 4); // lists with lights, not empty walks
      if (!prepass) expect(plaza.masks).toBeGreaterThan(0); // records over the capacity: the mask walk
      if (prepass) {
        expect(panes.masks).toBeGreaterThan(0); // in front of the depth: no list
        expect(panes.lights).toBeGreaterThan(0);
        expect(hiddenToo.hidden).toBeGreaterThan(0); // drawn without depth testing: some fragments are hidden
        expect(hiddenToo.hiddenLit).toBe(0); // and walk nothing
      }
      expect(gl.getError()).toBe(gl.NO_ERROR);
    } finally {
      r.dispose();
      cl.dispose();
    }
  });
});
