// Pass compact: one fragment per cluster that can hold a light (glsl/compact.vert draws one quad
// per tile over its clusters' record slots), written straight into the records: an RGBA32UI
// array texture, one layer per render target (glsl/records.glsl). Each fragment ANDs its tile
// and slice masks, walks the set bits in ascending order, keeps the lights whose sphere (and
// cone) meet the cluster's box and writes {count, 16-bit indices}. A record of more layers than
// one pass can write takes more passes; after the first, a copy of the count layer lets each
// later pass start only where the cluster has indices left for it.

import { buildProgram } from '../gl/program.js';
import { storageTexture } from '../gl/textures.js';
import { bindTextures } from '../gl/textures.js';
import { applyFrame, frameLocations } from './frame.js';
import { MAX_PASS_LAYERS } from './layout.js';

const TEXTURES = ['clTileMask', 'clSliceMask', 'clSliceLevels', 'clTileOcc', 'clSliceOcc', 'clBounds', 'clTiles', 'clCounts0'];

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
  /** @type {{tex: WebGLTexture, read: WebGLFramebuffer, draw: WebGLFramebuffer} | null} */ let counts = null;
  /** @type {import('./layout.js').Layout | null} */ let layout = null;

  function release() {
    for (const p of passes) tracker.release(p.fb);
    if (counts) for (const o of [counts.read, counts.draw, counts.tex]) tracker.release(o);
    tracker.release(records);
    passes = []; counts = null; records = null;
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
        const tex = storageTexture(gl, tracker, gl.RGBA32UI, l.recordWidth, l.recordHeight);
        const read = tracker.framebuffer(), draw = tracker.framebuffer();
        gl.bindFramebuffer(gl.FRAMEBUFFER, read);
        gl.framebufferTextureLayer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, records, 0, 0);
        gl.bindFramebuffer(gl.FRAMEBUFFER, draw);
        gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, tex, 0);
        gl.bindFramebuffer(gl.FRAMEBUFFER, null);
        counts = { tex, read, draw };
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
      passes.forEach((pass, p) => {
        gl.bindFramebuffer(gl.FRAMEBUFFER, pass.fb);
        // Tiles without a light draw no quad: their clusters' counts must read 0.
        if (p === 0) gl.clearBufferuiv(gl.COLOR, 0, [0, 0, 0, 0]);
        const { program, locs } = programFor(pass.layers);
        gl.useProgram(program);
        applyFrame(gl, locs, u);
        bindTextures(gl, [[locs.clTileMask, t.tileMask], [locs.clSliceMask, t.sliceMask], [locs.clSliceLevels, t.sliceLevels], [locs.clTileOcc, t.tileOcc], [locs.clSliceOcc, t.sliceOcc],
          [locs.clBounds, t.bounds], [locs.clTiles, t.tiles], [locs.clCounts0, p > 0 && counts ? counts.tex : null]]);
        gl.uniform2f(locs.clTarget, l.recordWidth, l.recordHeight);
        gl.uniform1i(locs.clPass, p);
        gl.drawArrays(gl.TRIANGLES, 0, 6 * l.tiles);
        if (p === 0 && counts) {
          // The count layer, copied for the later passes (a texture cannot be read and written at once).
          gl.bindFramebuffer(gl.READ_FRAMEBUFFER, counts.read);
          gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, counts.draw);
          gl.blitFramebuffer(0, 0, l.recordWidth, l.recordHeight, 0, 0, l.recordWidth, l.recordHeight, gl.COLOR_BUFFER_BIT, gl.NEAREST);
          gl.bindFramebuffer(gl.READ_FRAMEBUFFER, null);
        }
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
