// Depth-aware culling is as exact as the plain path wherever the plain path is exact, and never
// walks more lights: far from the origin without setOrigin (the depth rebuilt from a float32
// position and the depth buffer's disagree there), with an extreme near/far ratio, with an
// infinite far plane, and with transparent surfaces the pre-pass did not see. A fragment outside
// the depths its tile's lists serve walks the masks instead (glsl/clustered.glsl): the image
// equals the brute-force loop in every case.
import { describe, expect, test } from 'vitest';
import { mat4 } from 'gl-matrix';
import { createClusteredLighting } from '../src/index.js';
import { plazaLights, plazaMesh } from '../scenes/plaza.js';
import * as twgl from 'twgl.js';
import { createSceneRenderer, DEPTH_FRAG } from '../scenes/renderer.js';
import { compareImages, glassOverOpaque, makeContext, renderPixels, walkedImage } from './helpers/gpu.js';

const W = 96, H = 64;

/**
 * The plaza shifted by `offset` in x and z, seen from its usual camera shifted alike.
 * @param {number} offset @param {{near?: number, far?: number, infinite?: boolean}} [o]
 */
function shiftedPlaza(offset, o = {}) {
  const O = [offset, 0, offset];
  const mesh = plazaMesh();
  for (let i = 0; i < mesh.position.length; i += 3) { mesh.position[i] += O[0]; mesh.position[i + 2] += O[2]; }
  const lights = plazaLights(1024).map((l) => ({ ...l, position: [l.position[0] + O[0], l.position[1], l.position[2] + O[2]] }));
  const eye = [O[0], 12, O[2] + 40], target = [O[0], 0, O[2]];
  const view = mat4.lookAt(new Float64Array(16), eye, target, [0, 1, 0]);
  const near = o.near ?? 0.1, far = o.far ?? 200;
  const projection = o.infinite ? mat4.perspective(new Float64Array(16), Math.PI / 3, W / H, near, Infinity) : mat4.perspective(new Float64Array(16), Math.PI / 3, W / H, near, far);
  const viewProj = mat4.multiply(new Float64Array(16), projection, view);
  return { mesh, lights, view, projection, viewProj, eye, near, far };
}

/**
 * A depth-only draw of `mesh` whose vertex shader computes the same position as the scene
 * renderer's but rounds it differently (the matrix's columns summed in the other order, no
 * `invariant`), as an application's own depth program may: far from the origin its depths differ
 * from the shading pass's by much more than a step of the depth buffer.
 * @param {WebGL2RenderingContext} gl @param {{position: ArrayLike<number>}} mesh @param {ArrayLike<number>} viewProj
 * @returns {{draw: (g: WebGL2RenderingContext) => void, dispose: () => void}}
 */
function reorderedDepthDraw(gl, mesh, viewProj) {
  const vs = `#version 300 es
in vec3 position;
uniform mat4 uViewProj;
void main() { gl_Position = uViewProj[3] + uViewProj[2] * position.z + uViewProj[1] * position.y + uViewProj[0] * position.x; }`;
  const p = twgl.createProgramInfo(gl, [vs, DEPTH_FRAG], { errorCallback: (m) => { throw new Error(m); } });
  const buffers = twgl.createBufferInfoFromArrays(gl, { position: mesh.position });
  const vao = twgl.createVertexArrayInfo(gl, p, buffers);
  return {
    draw(g) {
      g.useProgram(p.program);
      twgl.setBuffersAndAttributes(g, p, vao);
      twgl.setUniforms(p, { uViewProj: viewProj });
      twgl.drawBufferInfo(g, vao);
      g.bindVertexArray(null);
    },
    dispose() {
      gl.deleteProgram(p.program);
      gl.deleteVertexArray(/** @type {WebGLVertexArrayObject} */ (vao.vertexArrayObject));
      for (const b of Object.values(buffers.attribs || {})) gl.deleteBuffer(b.buffer);
    },
  };
}

/**
 * Render the scene with and without depth-aware culling (the module's pre-pass): both images, the
 * brute-force image, and the lights walked per fragment in each.
 * @param {ReturnType<typeof shiftedPlaza>} s @param {boolean} [infinite]
 * @param {boolean} [reordered] draw the pre-pass with reorderedDepthDraw instead of the renderer's depth program
 */
function renderBoth(s, infinite = false, reordered = false) {
  const { gl } = makeContext(W, H);
  const camera = { view: s.view, projection: s.projection, ...(infinite ? { near: s.near, far: 150 } : {}) };
  /** @param {'off' | 'auto'} depthCulling */
  const make = (depthCulling) => {
    const cl = createClusteredLighting(gl, { maxLights: 1024, tileSize: 8, slices: 16, depthCulling, checkErrors: true });
    cl.setLights(s.lights);
    cl.resize(W, H);
    return cl;
  };
  const plain = make('off'), deep = make('auto');
  const rp = createSceneRenderer(gl, plain, s.mesh), rd = createSceneRenderer(gl, deep, s.mesh);
  plain.update(camera);
  const own = reordered ? reorderedDepthDraw(gl, s.mesh, s.viewProj) : null;
  deep.update({ ...camera, depth: deep.depthPrepass(own ? own.draw : rd.drawDepth(s.viewProj)) });
  const f = { viewProj: s.viewProj, eye: s.eye };
  const images = { plain: renderPixels(gl, rp, { ...f, mode: 0 }), depth: renderPixels(gl, rd, { ...f, mode: 0 }), brute: renderPixels(gl, rd, { ...f, mode: 1 }) };
  const walked = { plain: walkedImage(gl, plain, s.mesh, s.viewProj, W, H), depth: walkedImage(gl, deep, s.mesh, s.viewProj, W, H) };
  expect(gl.getError()).toBe(gl.NO_ERROR);
  return { gl, images, walked, plain, deep, dispose: () => { rp.dispose(); rd.dispose(); plain.dispose(); deep.dispose(); own?.dispose(); } };
}

/** Per fragment, lights walked with depth culling against without: how many fragments walk more. */
function compareWalked(w) {
  let more = 0, fragments = 0, sumPlain = 0, sumDepth = 0;
  for (let p = 0; p < W * H; p++) {
    if (w.plain[4 * p + 3] === 0) continue;
    fragments++;
    sumPlain += w.plain[4 * p]; sumDepth += w.depth[4 * p];
    if (w.depth[4 * p] > w.plain[4 * p]) more++;
  }
  return { more, fragments, plain: sumPlain / fragments, depth: sumDepth / fragments };
}

describe('depth-aware culling far from the origin, without setOrigin', () => {
  test.each([0, 1e5, 1e6])('world offset %d: the image equals brute force, as the plain path\'s does', (offset) => {
    const r = renderBoth(shiftedPlaza(offset));
    const plainVsBrute = compareImages(r.images.plain, r.images.brute), depthVsBrute = compareImages(r.images.depth, r.images.brute);
    const w = compareWalked(r.walked);
    console.log(`offset ${offset}: plain vs brute ${plainVsBrute.diffPixels} px, depth vs brute ${depthVsBrute.diffPixels} px, ` +
      `lights walked per fragment ${w.plain.toFixed(2)} -> ${w.depth.toFixed(2)}, fragments walking more with depth ${w.more} of ${w.fragments}`);
    expect(plainVsBrute.litFraction).toBeGreaterThan(0.1);
    expect(depthVsBrute.diffPixels).toBe(plainVsBrute.diffPixels); // exact wherever the plain path is
    expect(depthVsBrute.diffPixels).toBe(0);
    r.dispose();
  });
});

// The hidden-fragment skip (depthPrepass's skipHidden, on by default; glsl/tiles.glsl clHidden)
// compares the fragment's view depth, rebuilt from its position, with the view depth of the
// pre-pass's texel at its pixel, beyond a slack of 2^-12 of the depth and the eye's distance from
// the origin. A pre-pass program that rounds positions differently from the shading program puts
// the visible surface itself a little behind its own depth; the slack keeps it lit. Measured while
// writing this test: comparing window depths (gl_FragCoord.z against the texel) with a margin of
// one depth step alone, the 1e5 and 1e6 images lost the light of 958 and 795 of 6,144 pixels.
describe('a depth pre-pass that rounds positions differently from the shading pass', () => {
  test.each([0, 1e5, 1e6])('world offset %d: the image equals brute force', (offset) => {
    const r = renderBoth(shiftedPlaza(offset), false, true);
    const cmp = compareImages(r.images.depth, r.images.brute);
    console.log(`offset ${offset}, reordered depth program: depth vs brute ${cmp.diffPixels} px (lit ${(100 * cmp.litFraction).toFixed(1)} %)`);
    expect(cmp.litFraction).toBeGreaterThan(0.1);
    expect(cmp.diffPixels).toBe(0);
    expect(r.gl.getError()).toBe(r.gl.NO_ERROR);
    r.dispose();
  });
});

describe('depth-aware culling never walks more lights than the plain path', () => {
  test.each([
    ['near 0.1, far 200', {}],
    ['near 1e-4, far 1e7', { near: 1e-4, far: 1e7 }],
  ])('%s: no fragment walks more, and the image equals brute force', (_, o) => {
    const r = renderBoth(shiftedPlaza(0, o));
    const w = compareWalked(r.walked);
    console.log(`${_}: lights walked per fragment ${w.plain.toFixed(2)} -> ${w.depth.toFixed(2)}, fragments walking more with depth ${w.more} of ${w.fragments}`);
    expect(w.fragments).toBeGreaterThan(W * H * 0.5);
    expect(w.more).toBe(0);
    expect(w.depth).toBeLessThan(w.plain); // and shorter on average
    expect(compareImages(r.images.depth, r.images.brute).diffPixels).toBe(0);
    r.dispose();
  });

  test('infinite far plane: the slicing does not collapse, the lists get shorter, the image equals brute force', async () => {
    const r = renderBoth(shiftedPlaza(0, { infinite: true }), true);
    const w = compareWalked(r.walked);
    const { tiles } = await r.deep.readDepthBounds();
    const withGeometry = tiles.filter((t) => t.n > 0);
    console.log(`infinite far: lights walked per fragment ${w.plain.toFixed(2)} -> ${w.depth.toFixed(2)}, fragments walking more ${w.more}; ` +
      `${withGeometry.length} of ${tiles.length} tiles have clusters, depths ${Math.min(...withGeometry.map((t) => t.lo)).toFixed(2)}..${Math.max(...withGeometry.map((t) => t.hi)).toFixed(2)}`);
    expect(withGeometry.length).toBeGreaterThan(tiles.length / 2);
    for (const t of withGeometry) { expect(Number.isFinite(t.hi)).toBe(true); expect(t.hi).toBeLessThan(1000); }
    expect(w.more).toBe(0);
    expect(w.depth).toBeLessThan(w.plain);
    expect(compareImages(r.images.depth, r.images.brute).diffPixels).toBe(0);
    r.dispose();
  });
});

test('transparent panes the pre-pass did not see: their fragments walk the masks, the image equals brute force', () => {
  const s = shiftedPlaza(0);
  const { gl } = makeContext(W, H);
  const cl = createClusteredLighting(gl, { maxLights: 1024, tileSize: 8, slices: 16, checkErrors: true });
  cl.setLights(s.lights);
  cl.resize(W, H);
  const cmp = glassOverOpaque(gl, cl, s.mesh, s);
  expect(cmp.diffPixels).toBe(0);
  expect(cmp.litFraction).toBeGreaterThan(0.2);
  expect(gl.getError()).toBe(gl.NO_ERROR);
  cl.dispose();
});
