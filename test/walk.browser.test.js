// CL_FOR_EACH_LIGHT (glsl/clustered.glsl), the walk clShade and the three.js adapter run, against
// the clBegin/clNext cursor: per fragment the same lights in the same order, read back exactly
// (count, an order-sensitive hash, the sum of the places), on the record walk, the mask walk
// (clusters over a small capacity, glass in front of the pre-pass's depth) and hidden fragments.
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
 * sum of the places, whether the cursor walks the masks).
 * @param {string} chunk @param {'macro' | 'cursor'} how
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
  outWalk = uvec4(n, h, sum, c.overflow ? 1u : 0u);
}`;

/**
 * Draw `mesh` with each walk into an RGBA32UI target and read both back.
 * @param {WebGL2RenderingContext} gl @param {any} cl @param {{position: number[], normal: number[]}} mesh
 * @param {ArrayLike<number>} viewProj @param {boolean} depthTest false: every fragment lands (the last drawn wins)
 */
function walks(gl, cl, mesh, viewProj, depthTest) {
  const fbi = twgl.createFramebufferInfo(gl, [
    { internalFormat: gl.RGBA32UI, format: gl.RGBA_INTEGER, type: gl.UNSIGNED_INT, minMag: gl.NEAREST },
    /** @type {any} */ ({ format: gl.DEPTH_STENCIL, attachmentPoint: gl.DEPTH_STENCIL_ATTACHMENT }),
  ], W, H);
  const buffers = twgl.createBufferInfoFromArrays(gl, { position: mesh.position, normal: mesh.normal });
  /** @type {Record<string, Uint32Array>} */ const out = {};
  for (const how of /** @type {const} */ (['macro', 'cursor'])) {
    const p = twgl.createProgramInfo(gl, [SCENE_VERT, walkFragment(cl.glsl, how)], { errorCallback: (m) => { throw new Error(m); } });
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
    gl.deleteProgram(p.program);
  }
  disposeTarget(gl, fbi, buffers);
  return out;
}

/** Pixels where the two walks differ, pixels with a fragment, lights walked, and of the mask walk. @param {Record<string, Uint32Array>} w */
function compare(w) {
  let differ = 0, fragments = 0, lights = 0, masks = 0;
  for (let i = 0; i < W * H; i++) {
    if (w.cursor[4 * i] === 0xFFFFFFFF) continue;
    fragments++;
    lights += w.cursor[4 * i];
    if (w.cursor[4 * i + 3]) masks++;
    for (let k = 0; k < 3; k++) if (w.macro[4 * i + k] !== w.cursor[4 * i + k]) { differ++; break; }
  }
  return { differ, fragments, lights, masks };
}

describe('CL_FOR_EACH_LIGHT walks what clBegin/clNext walk', () => {
  const cam = camera({ ...PLAZA_CAMERA, aspect: W / H });
  const glass = () => addWall(addWall(emptyMesh(), [0, 2, 24], 10, 4, [0, 0, 1]), [3, 1.5, 18], 6, 3, [0, 0, 1]);

  test.each([
    ['no depth, automatic capacity (its first frame overflows some clusters)', {}, false],
    ['no depth, capacity 4 (clusters over it walk the masks)', { maxLightsPerCluster: 4 }, false],
    ['depth pre-pass, glass in front of it (no list: the masks), capacity 8', { maxLightsPerCluster: 8 }, true],
  ])('%s: the same lights in the same order at every fragment', (_, options, prepass) => {
    const { gl } = makeContext(W, H);
    gl.getExtension('EXT_color_buffer_float');
    const cl = createClusteredLighting(gl, { maxLights: 1024, checkErrors: true, ...options });
    cl.setLights(plazaLights(1024));
    cl.resize(W, H);
    const opaque = plazaMesh();
    const r = createSceneRenderer(gl, cl, opaque);
    const depth = prepass ? cl.depthPrepass(r.drawDepth(cam.viewProj)) : undefined;
    cl.update({ view: cam.view, projection: cam.projection, depth });
    const plaza = compare(walks(gl, cl, opaque, cam.viewProj, true));
    const hiddenToo = compare(walks(gl, cl, opaque, cam.viewProj, false)); // every fragment lands, hidden ones too
    const panes = compare(walks(gl, cl, glass(), cam.viewProj, false));
    console.log(`walk: ${JSON.stringify({ plaza, hiddenToo, panes })}`);
    for (const c of [plaza, hiddenToo, panes]) expect(c.differ).toBe(0);
    expect(plaza.fragments).toBeGreaterThan(W * H / 3);
    expect(plaza.lights).toBeGreaterThan(plaza.fragments); // lists with lights, not empty walks
    if (options.maxLightsPerCluster === 4) expect(plaza.masks).toBeGreaterThan(0);
    if (prepass) expect(panes.masks).toBeGreaterThan(0);
    expect(gl.getError()).toBe(gl.NO_ERROR);
    r.dispose();
    cl.dispose();
  });
});
