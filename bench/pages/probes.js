// Measurement passes of the benchmark (not timed): the physically based reference image and the
// culling counts. The reference loops over every light (infinite range), so it runs in light
// batches (one draw per batch, additive RGBA32F blending) and no single draw runs long enough
// to trip a GPU watchdog; the counts find the reaching lights through a bucket grid (buckets.js). Visible fragments only: a depth pre-pass, then EQUAL depth
// with a stencil that admits the first fragment per pixel, i.e. the one a single LESS pass keeps.

import * as twgl from 'twgl.js';
import { DEPTH_FRAG, SCENE_VERT, SURFACE_INPUTS } from '../../scenes/renderer.js';
import { buildBuckets, uploadBuckets } from './buckets.js';
import { LIGHT_FLOATS } from 'webgl-clustered-lights';

/** @param {string} chunk */
const probeFrag = (chunk) => `#version 300 es
precision highp float;
${chunk}
${SURFACE_INPUTS}
uniform int uKind;   // 0: physical reference, 1: culling counts (bucketed), 2: reaching lights by a loop over all
uniform int uFirst;  // this batch: lights uFirst .. uLast-1 (kinds 0 and 2)
uniform int uLast;
uniform highp isampler2D uBucketCells;   // per bucket: first index, count
uniform highp isampler2D uBucketIndices; // light indices, 4096 per row
uniform vec2 uBucketOrigin;
uniform float uBucketCell;
uniform ivec2 uBucketDims;
out vec4 outColor;

// The fragment "truly" receives light i: the chunk's clReaches (inside its range, and inside its
// cone for spots: the same float32 tests as the shading in glsl/brdf.glsl).
bool reaches(vec3 p, int i) { return clReaches(clFetchLight(i), p); }

void main() {
  ClSurface s = SCENE_SURFACE;
  float first = uFirst == 0 ? 1.0 : 0.0; // alpha counts fragments once, in the first batch
  if (uKind == 0) {
    vec3 sum = vec3(0.0);
    for (int i = uFirst; i < uLast; i++) sum += clShadeLightPhysical(s, clFetchLight(i));
    outColor = vec4(sum, first);
  } else if (uKind == 2) {
    float reach = 0.0;
    for (int i = uFirst; i < uLast; i++) if (reaches(vPos, i)) reach += 1.0;
    outColor = vec4(0.0, reach, 0.0, first);
  } else {
    // Lights the list makes the shader evaluate, and those of them that reach: the list has no
    // duplicates, so the second is the reaching lights found in the list.
    float evaluated = 0.0, found = 0.0, reach = 0.0;
    ClCursor c = clBegin(gl_FragCoord.xy, vPos);
    bool walk = c.overflow;
    float entries = float(c.count);
    while (clNext(c)) {
      evaluated += 1.0;
      if (reaches(vPos, c.light)) found += 1.0;
    }
    ivec2 b = ivec2(floor((vPos.xz - uBucketOrigin) / uBucketCell));
    if (all(greaterThanEqual(b, ivec2(0))) && all(lessThan(b, uBucketDims))) {
      ivec2 sc = texelFetch(uBucketCells, b, 0).xy;
      for (int k = sc.x; k < sc.x + sc.y; k++) if (reaches(vPos, texelFetch(uBucketIndices, ivec2(k & 4095, k >> 12), 0).x)) reach += 1.0;
    }
    // alpha: 1 + the entries the fragment walks (those it skips by their parts masks included)
    outColor = vec4(evaluated, reach, found, 1.0 + (walk ? evaluated : entries));
  }
}
`;

/**
 * @param {WebGL2RenderingContext} gl
 * @param {{glsl: string, setUniforms: (p: twgl.ProgramInfo) => void, packedLights: Float32Array, lightSlots: Int32Array, lightCount: number}} cl
 * @param {{position: number[], normal: number[]}} mesh
 * @param {number} width @param {number} height
 */
export function createProbes(gl, cl, mesh, width, height) {
  if (!gl.getExtension('EXT_color_buffer_float')) throw new Error('EXT_color_buffer_float missing: no float targets for the measurements');
  if (!gl.getExtension('EXT_float_blend')) throw new Error('EXT_float_blend missing: the measurement batches add up in RGBA32F');
  const onError = (/** @type {string} */ m) => { throw new Error(`probe shader: ${m}`); };
  const probe = twgl.createProgramInfo(gl, [SCENE_VERT, probeFrag(cl.glsl)], { errorCallback: onError });
  const depth = twgl.createProgramInfo(gl, [SCENE_VERT, DEPTH_FRAG], { errorCallback: onError });
  const bufferInfo = twgl.createBufferInfoFromArrays(gl, { position: mesh.position, normal: mesh.normal });
  const fbi = twgl.createFramebufferInfo(gl, [
    { internalFormat: gl.RGBA32F, format: gl.RGBA, type: gl.FLOAT, minMag: gl.NEAREST },
    { format: gl.DEPTH_STENCIL, attachmentPoint: gl.DEPTH_STENCIL_ATTACHMENT },
  ], width, height);
  // The probe shader fetches lights by their place in the GPU's store (cl.lightSlots), so the
  // buckets list places: the packed lights in that order.
  const slots = cl.lightSlots, packed = cl.packedLights, gpuOrder = new Float32Array(slots.length * LIGHT_FLOATS);
  slots.forEach((i, s) => gpuOrder.set(packed.subarray(i * LIGHT_FLOATS, (i + 1) * LIGHT_FLOATS), s * LIGHT_FLOATS));
  const buckets = buildBuckets(gpuOrder, cl.lightCount);
  const bt = uploadBuckets(gl, buckets);
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);

  /**
   * One measurement image, RGBA32F, bottom row first.
   * @param {0 | 1 | 2} kind @param {{viewProj: ArrayLike<number>, eye: number[], material: any, batch: number}} f
   */
  function render(kind, f) {
    twgl.bindFramebufferInfo(gl, fbi);
    gl.clearColor(0, 0, 0, 0);
    gl.clearStencil(0);
    gl.enable(gl.DEPTH_TEST);
    gl.depthMask(true);
    gl.depthFunc(gl.LESS);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT | gl.STENCIL_BUFFER_BIT);
    gl.colorMask(false, false, false, false);
    gl.useProgram(depth.program);
    twgl.setBuffersAndAttributes(gl, depth, bufferInfo);
    twgl.setUniforms(depth, { uViewProj: f.viewProj });
    twgl.drawBufferInfo(gl, bufferInfo);
    gl.colorMask(true, true, true, true);
    gl.depthMask(false);
    gl.depthFunc(gl.EQUAL);
    gl.enable(gl.BLEND);
    gl.blendFunc(gl.ONE, gl.ONE);
    gl.enable(gl.STENCIL_TEST);
    gl.stencilFunc(gl.EQUAL, 0, 0xff);
    gl.stencilOp(gl.KEEP, gl.KEEP, gl.INCR);
    gl.useProgram(probe.program);
    twgl.setBuffersAndAttributes(gl, probe, bufferInfo);
    cl.setUniforms(probe);
    const m = f.material, count = cl.lightCount;
    const batch = kind === 1 ? Math.max(1, count) : f.batch; // the bucketed counts need no batches
    for (let first = 0; first < Math.max(1, count); first += batch) {
      gl.clear(gl.STENCIL_BUFFER_BIT); // each batch admits the first fragment per pixel again
      twgl.setUniforms(probe, {
        uViewProj: f.viewProj, uEye: f.eye, uAlbedo: m.albedo, uRoughness: m.roughness, uMetallic: m.metallic,
        uKind: kind, uFirst: first, uLast: Math.min(count, first + batch),
        uBucketCells: bt.cells, uBucketIndices: bt.indices, ...bt.uniforms,
      });
      twgl.drawBufferInfo(gl, bufferInfo);
      gl.finish(); // one batch at a time: keeps every GPU submission short
    }
    gl.disable(gl.STENCIL_TEST);
    gl.disable(gl.BLEND);
    gl.depthFunc(gl.LESS);
    gl.depthMask(true);
    const out = new Float32Array(width * height * 4);
    gl.readPixels(0, 0, width, height, gl.RGBA, gl.FLOAT, out);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    return out;
  }

  return {
    buckets: { cell: buckets.cell, nx: buckets.nx, nz: buckets.nz, entries: buckets.total, maxPerBucket: buckets.maxPerBucket },
    /** Physical reference (inverse square, no range) x exposure 1; alpha 1 where a surface is. @param {any} f */
    reference: (f) => render(0, f),
    /**
     * Culling counts over the visible fragments. With `check`, the reaching lights are also
     * counted by a loop over every light, and any difference from the buckets is reported.
     * @param {any} f @param {boolean} [check]
     */
    counts(f, check = false) {
      const px = render(1, f);
      const full = check ? render(2, f) : null;
      /** @type {number[]} */ const evaluated = [];
      let sumEval = 0, sumReach = 0, sumWalked = 0, falseNegatives = 0, fragments = 0, maxReach = 0, bucketMismatches = 0;
      for (let p = 0; p < px.length; p += 4) {
        if (px[p + 3] < 0.5) continue; // background
        fragments++;
        evaluated.push(px[p]);
        sumEval += px[p]; sumReach += px[p + 1]; sumWalked += px[p + 3] - 1;
        if (px[p + 1] > maxReach) maxReach = px[p + 1];
        falseNegatives += px[p + 1] - px[p + 2];
        if (full && full[p + 1] !== px[p + 1]) bucketMismatches++;
      }
      evaluated.sort((a, b) => a - b);
      const pick = (/** @type {number} */ q) => (evaluated.length ? evaluated[Math.min(evaluated.length - 1, Math.floor(q * evaluated.length))] : 0);
      return {
        fragments,
        evaluatedPerFragment: { mean: fragments ? sumEval / fragments : 0, p99: pick(0.99), max: evaluated.length ? evaluated[evaluated.length - 1] : 0 },
        reachingPerFragment: { mean: fragments ? sumReach / fragments : 0, max: maxReach },
        // entries walked (an entry whose parts mask misses the fragment is skipped unfetched: not evaluated)
        walkedPerFragment: { mean: fragments ? sumWalked / fragments : 0 },
        // Ratio of means (sum evaluated / sum reaching): defined even where a fragment has no light.
        falsePositiveRatio: sumReach ? sumEval / sumReach : null,
        falseNegatives,
        bucketCheck: full ? { mismatchedPixels: bucketMismatches } : null,
      };
    },
    dispose() {
      gl.deleteProgram(probe.program); gl.deleteProgram(depth.program);
      gl.deleteTexture(bt.cells); gl.deleteTexture(bt.indices);
      for (const a of Object.values(bufferInfo.attribs || {})) gl.deleteBuffer(a.buffer);
      gl.deleteFramebuffer(fbi.framebuffer);
      for (const a of fbi.attachments) (a instanceof WebGLTexture ? gl.deleteTexture(a) : gl.deleteRenderbuffer(a));
    },
  };
}
