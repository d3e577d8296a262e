// Pass compact: one fragment per cluster that can hold a light (glsl/compact.vert draws one quad
// per tile over its clusters' record slots), written straight into the records: an RGBA32UI
// array texture, one layer per render target (glsl/records.glsl). Each fragment ANDs its tile
// and slice masks, walks the set bits in ascending order, keeps the lights whose sphere (and
// cone) meet the cluster's box and writes {count, depths, entries}. A record of more layers than
// one pass can write takes more passes; a later pass reads copies of the count layer (where the
// cluster has entries left for it) and of the last layer of the pass before (where to resume).

import { buildProgram } from '../gl/program.js';
import { storageTexture } from '../gl/textures.js';
import { bindTextures } from '../gl/textures.js';
import { applyFrame, frameLocations } from './frame.js';
import { MAX_PASS_LAYERS } from './layout.js';

const TEXTURES = ['clTileMask', 'clSliceMask', 'clSliceLevels', 'clTileOcc', 'clSliceOcc', 'clBounds', 'clTiles', 'clCounts0', 'clResume'];

/**
 * @param {WebGL2RenderingContext} gl @param {import('./frame.js').PassContext} ctx
 */
export function createCompactPass(gl, ctx) {
  const { tracker } = ctx;
  /** @type {Map<number, {program: WebGLProgram, locs: Record<string, WebGLUniformLocation | null>}>} */ const programs = new Map();
  /** The program of a pass writing `n` layers (one per render target); n is the device's, so one is built. @param {number} n */
  function programFor(n) {
    let p = programs.get(n);
    if (!p) {
      const names = Array.from({ length: n }, (_, k) => `cr${k}`);
      const program = buildProgram(gl, tracker, {
        pass: 'compact', vert: 'compact.vert', frag: 'compact.frag', sources: ctx.sources,
        defines: {
          ...ctx.defines, CL_PASS_LAYERS: n,
          CL_RECORD_OUTPUTS: names.map((v, k) => `layout(location = ${k}) out uvec4 ${v};`).join(' '),
          CL_RECORD_WRITE: names.map((v, k) => `${v} = rec[${k}];`).join(' '),
          CL_RECORD_ZERO: names.map((v) => `${v} = uvec4(0u);`).join(' '),
        },
      });
      p = { program, locs: frameLocations(gl, program, [...TEXTURES, 'clTarget', 'clPass']) };
      programs.set(n, p);
    }
    return p;
  }
  // Render targets a pass writes: the device's, so that one program is built, here, for every capacity.
  const passLayers = Math.max(1, Math.min(MAX_PASS_LAYERS, gl.getParameter(gl.MAX_DRAW_BUFFERS), gl.getParameter(gl.MAX_COLOR_ATTACHMENTS)));
  programFor(passLayers);
  const vao = tracker.vertexArray();
  /** @type {WebGLTexture | null} */ let records = null;
  /** @type {{fb: WebGLFramebuffer, layers: number}[]} */ let passes = [];
  // Later passes read two copies: the count layer, and the last layer of the pass before (where to resume).
  /** @type {{tex: WebGLTexture, draw: WebGLFramebuffer, resume: WebGLTexture, resumeDraw: WebGLFramebuffer, read: WebGLFramebuffer[]} | null} */ let copies = null;
  /** @type {import('./layout.js').Layout | null} */ let layout = null;

  function release() {
    for (const p of passes) tracker.release(p.fb);
    if (copies) for (const o of [...copies.read, copies.draw, copies.tex, copies.resumeDraw, copies.resume]) tracker.release(o);
    tracker.release(records);
    passes = []; copies = null; records = null;
  }

  /** A framebuffer reading layer k of the records. @param {number} k */
  function layerReader(k) {
    const fb = tracker.framebuffer();
    gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
    gl.framebufferTextureLayer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, records, 0, k);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    return fb;
  }

  /** A texture of the records' size and a framebuffer drawing into it. */
  function copyTarget() {
    const tex = storageTexture(gl, tracker, gl.RGBA32UI, /** @type {any} */ (layout).recordWidth, /** @type {any} */ (layout).recordHeight);
    const draw = tracker.framebuffer();
    gl.bindFramebuffer(gl.FRAMEBUFFER, draw);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, tex, 0);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    return { tex, draw };
  }

  /**
   * A framebuffer with layers first..first+n-1 of the records as its render targets, of `outputs`
   * draw buffers (the program's): the ones past the record's last layer are NONE, their writes dropped.
   * @param {number} first @param {number} n @param {number} outputs
   */
  function layersTarget(first, n, outputs) {
    const fb = tracker.framebuffer();
    gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
    for (let k = 0; k < n; k++) gl.framebufferTextureLayer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0 + k, records, 0, first + k);
    gl.drawBuffers(Array.from({ length: outputs }, (_, k) => (k < n ? gl.COLOR_ATTACHMENT0 + k : gl.NONE)));
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    return fb;
  }

  return {
    /** the records, an RGBA32UI array texture (glsl/records.glsl) */
    get texture() { return records; },
    /** @param {import('./layout.js').Layout} l */
    resize(l) {
      release();
      layout = l;
      records = tracker.texture();
      gl.bindTexture(gl.TEXTURE_2D_ARRAY, records);
      gl.texStorage3D(gl.TEXTURE_2D_ARRAY, 1, gl.RGBA32UI, l.recordWidth, l.recordHeight, l.recordLayers);
      for (const [k, v] of [[gl.TEXTURE_MIN_FILTER, gl.NEAREST], [gl.TEXTURE_MAG_FILTER, gl.NEAREST]]) gl.texParameteri(gl.TEXTURE_2D_ARRAY, k, v);
      gl.bindTexture(gl.TEXTURE_2D_ARRAY, null);
      for (let first = 0; first < l.recordLayers; first += l.passLayers) {
        passes.push({ fb: layersTarget(first, Math.min(l.passLayers, l.recordLayers - first), l.passLayers), layers: l.passLayers });
      }
      if (passes.length > 1) {
        const count = copyTarget(), resume = copyTarget();
        // read[0]: the count layer; read[p]: the last layer of pass p - 1
        const read = [layerReader(0), ...passes.slice(1).map((_, p) => layerReader((p + 1) * l.passLayers - 1))];
        copies = { tex: count.tex, draw: count.draw, resume: resume.tex, resumeDraw: resume.draw, read };
      }
    },
    /**
     * @param {import('../glsl/frameUniforms.js').FrameUniforms} u
     * @param {{tileMask: WebGLTexture, sliceMask: WebGLTexture, sliceLevels: WebGLTexture, tileOcc: WebGLTexture, sliceOcc: WebGLTexture, bounds: WebGLTexture,
     *          tiles: WebGLTexture}} t
     */
    run(u, t) {
      const l = /** @type {import('./layout.js').Layout} */ (layout);
      gl.bindVertexArray(vao);
      gl.viewport(0, 0, l.recordWidth, l.recordHeight);
      /** @param {WebGLFramebuffer} from @param {WebGLFramebuffer} to */
      const copy = (from, to) => {
        gl.bindFramebuffer(gl.READ_FRAMEBUFFER, from);
        gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, to);
        gl.blitFramebuffer(0, 0, l.recordWidth, l.recordHeight, 0, 0, l.recordWidth, l.recordHeight, gl.COLOR_BUFFER_BIT, gl.NEAREST);
        gl.bindFramebuffer(gl.READ_FRAMEBUFFER, null);
      };
      passes.forEach((pass, p) => {
        // Copies the pass reads (a texture cannot be read and written at once).
        if (p > 0 && copies) {
          if (p === 1) copy(copies.read[0], copies.draw);
          copy(copies.read[p], copies.resumeDraw);
        }
        gl.bindFramebuffer(gl.FRAMEBUFFER, pass.fb);
        // Tiles without a light draw no quad: their clusters' counts must read 0.
        if (p === 0) gl.clearBufferuiv(gl.COLOR, 0, [0, 0, 0, 0]);
        const { program, locs } = programFor(pass.layers);
        gl.useProgram(program);
        applyFrame(gl, locs, u);
        bindTextures(gl, [[locs.clTileMask, t.tileMask], [locs.clSliceMask, t.sliceMask], [locs.clSliceLevels, t.sliceLevels], [locs.clTileOcc, t.tileOcc], [locs.clSliceOcc, t.sliceOcc],
          [locs.clBounds, t.bounds], [locs.clTiles, t.tiles], [locs.clCounts0, copies ? copies.tex : null], [locs.clResume, copies ? copies.resume : null]]);
        gl.uniform2f(locs.clTarget, l.recordWidth, l.recordHeight);
        gl.uniform1i(locs.clPass, p);
        gl.drawArrays(gl.TRIANGLES, 0, 6 * l.tiles);
      });
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      gl.bindVertexArray(null);
    },
    dispose() {
      release();
      for (const p of programs.values()) tracker.release(p.program);
      programs.clear();
      tracker.release(vao);
    },
  };
}
