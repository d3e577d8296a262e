// Pass compact: one fragment per cluster that can hold a light (glsl/compact.vert draws one quad
// per tile over its clusters' record slots), written straight into the records: an RGBA32UI
// array texture, one layer per render target (glsl/records.glsl). Each fragment ANDs its tile
// and slice masks, walks the set bits in ascending order, keeps the lights whose sphere (and
// cone) meet the cluster's box and writes {count, depths, entries}. A record of more layers than
// one pass writes takes a chain of passes: each writes one layer fewer, and its last render
// target, one of two RG32UI state textures (ping-pong), tells the next pass where the walk
// stands (entries found, last light written). A pass stops when its part is full, so each
// candidate is tested once. The chain ends with compactCount.frag, which writes the final
// count over pass 0's in the header (red channel only).

import { buildProgram } from '../gl/program.js';
import { storageTexture } from '../gl/textures.js';
import { bindTextures } from '../gl/textures.js';
import { applyFrame, frameLocations } from './frame.js';
import { passTargets } from './layout.js';

const TEXTURES = ['clTileMask', 'clSliceMask', 'clSliceLevels', 'clTileOcc', 'clSliceOcc', 'clBounds', 'clTiles', 'clState'];
/** clState's texture unit: bindTextures gives each texture of run()'s list (in this order) its index */
const STATE_UNIT = TEXTURES.indexOf('clState');

/**
 * @param {WebGL2RenderingContext} gl @param {import('./frame.js').PassContext} ctx
 */
export function createCompactPass(gl, ctx) {
  const { tracker } = ctx;
  // Render targets a pass writes: the device's, so that one program serves every capacity.
  const passLayers = passTargets(Math.min(gl.getParameter(gl.MAX_DRAW_BUFFERS), gl.getParameter(gl.MAX_COLOR_ATTACHMENTS)));
  /** The compaction program with or without the spot cone test (without: for a store that holds no spot). @param {boolean} spots */
  function buildCompact(spots) {
    const names = Array.from({ length: passLayers }, (_, k) => `cr${k}`);
    const program = buildProgram(gl, tracker, {
      pass: 'compact', vert: 'compact.vert', frag: 'compact.frag', sources: ctx.sources,
      defines: {
        ...ctx.defines, CL_PASS_LAYERS: passLayers, CL_SPOTS: spots,
        CL_RECORD_OUTPUTS: names.map((v, k) => `layout(location = ${k}) out uvec4 ${v};`).join(' '),
        CL_RECORD_WRITE: names.map((v, k) => `${v} = rec[${k}];`).join(' '),
        CL_RECORD_ZERO: names.map((v) => `${v} = uvec4(0u);`).join(' '),
      },
    });
    return { program, locs: frameLocations(gl, program, [...TEXTURES, 'clTarget', 'clPass', 'clPassLayers']) };
  }
  // both variants now: a store that gains or loses its spots switches without a compile in the frame
  const programs = { spots: buildCompact(true), points: buildCompact(false) };
  // The end of a chain: the final count into the header (compact.vert's quads, red channel only).
  const countProgram = buildProgram(gl, tracker, { pass: 'compact', vert: 'compact.vert', frag: 'compactCount.frag', sources: ctx.sources, defines: ctx.defines });
  const countLocs = frameLocations(gl, countProgram, [...TEXTURES, 'clState2', 'clTarget', 'clPassLayers']);
  const vao = tracker.vertexArray();
  /** @type {WebGLTexture | null} */ let records = null;
  /** framebuffers of the passes, in order @type {WebGLFramebuffer[]} */ let passes = [];
  /** A chain's state textures (ping-pong) and the framebuffer of the header layer. @type {{state: WebGLTexture[], header: WebGLFramebuffer} | null} */ let chain = null;
  /** @type {import('./layout.js').Layout | null} */ let layout = null;

  function release() {
    for (const fb of passes) tracker.release(fb);
    if (chain) for (const o of [...chain.state, chain.header]) tracker.release(o);
    tracker.release(records);
    passes = []; chain = null; records = null;
  }

  /**
   * A framebuffer with layers first..first+n-1 of the records as its first render targets, of
   * `outputs` draw buffers (the program's): those past the record's last layer are NONE, their
   * writes dropped; in a chain the last one is the state texture `state`.
   * @param {number} first @param {number} n @param {number} outputs @param {WebGLTexture | null} state
   */
  function layersTarget(first, n, outputs, state) {
    const fb = tracker.framebuffer();
    gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
    for (let k = 0; k < n; k++) gl.framebufferTextureLayer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0 + k, records, 0, first + k);
    if (state) gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0 + outputs - 1, gl.TEXTURE_2D, state, 0);
    gl.drawBuffers(Array.from({ length: outputs }, (_, k) => (k < n || (state && k === outputs - 1) ? gl.COLOR_ATTACHMENT0 + k : gl.NONE)));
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
      if (l.passes > 1) {
        const state = [0, 1].map(() => storageTexture(gl, tracker, gl.RG32UI, l.recordWidth, l.recordHeight));
        chain = { state, header: layersTarget(0, 1, 1, null) };
      }
      for (let p = 0, first = 0; first < l.recordLayers; p++, first += l.passRecordLayers) {
        const n = Math.min(l.passRecordLayers, l.recordLayers - first);
        passes.push(layersTarget(first, n, l.passLayers, chain ? chain.state[p & 1] : null));
      }
    },
    /**
     * @param {import('../glsl/frameUniforms.js').FrameUniforms} u
     * @param {{tileMask: WebGLTexture, sliceMask: WebGLTexture, sliceLevels: WebGLTexture, tileOcc: WebGLTexture, sliceOcc: WebGLTexture, bounds: WebGLTexture,
     *          tiles: WebGLTexture}} t
     * @param {boolean} spots might a light be a spot (false: the variant without the cone test)
     */
    run(u, t, spots) {
      const l = /** @type {import('./layout.js').Layout} */ (layout);
      gl.bindVertexArray(vao);
      gl.viewport(0, 0, l.recordWidth, l.recordHeight);
      /** @param {Record<string, WebGLUniformLocation | null>} locs @param {WebGLTexture | null} state @param {WebGLTexture | null} [state2] */
      const bind = (locs, state, state2 = null) => {
        applyFrame(gl, locs, u);
        bindTextures(gl, [[locs.clTileMask, t.tileMask], [locs.clSliceMask, t.sliceMask], [locs.clSliceLevels, t.sliceLevels], [locs.clTileOcc, t.tileOcc], [locs.clSliceOcc, t.sliceOcc],
          [locs.clBounds, t.bounds], [locs.clTiles, t.tiles], [locs.clState, state], [locs.clState2 ?? null, state2]]);
        gl.uniform2f(locs.clTarget, l.recordWidth, l.recordHeight);
        gl.uniform1i(locs.clPassLayers, l.passRecordLayers);
      };
      const { program, locs } = spots ? programs.spots : programs.points;
      // One program for the whole chain, its uniforms and textures set once: a pass changes only
      // the framebuffer, the state it reads and its number. A dense scene's chain is tens of
      // passes, and each GL call is CPU time in the browser (some forty calls a pass once, four
      // now: test/api.browser.test.js). The number stays a uniform: taken from gl_VertexID with
      // drawArrays' first it would save a call, but ANGLE on D3D11 has left `first` out of
      // gl_VertexID (KhronosGroup/WebGL issue 2770), which would make every pass pass 0.
      gl.useProgram(program);
      bind(locs, chain ? chain.state[1] : null);
      if (chain) gl.activeTexture(gl.TEXTURE0 + STATE_UNIT); // the unit whose binding the passes change
      passes.forEach((fb, p) => {
        gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
        // Tiles without a light draw no quad: their clusters' counts must read 0.
        if (p === 0) gl.clearBufferuiv(gl.COLOR, 0, [0, 0, 0, 0]);
        // The second state texture: a tile a later pass skips must not keep a count of the frame before.
        if (p === 1) gl.clearBufferuiv(gl.COLOR, l.passLayers - 1, [0, 0, 0, 0]);
        // pass p reads the state pass p - 1 wrote (pass 0 reads the other texture, unread; bound above)
        if (p > 0) gl.bindTexture(gl.TEXTURE_2D, /** @type {NonNullable<typeof chain>} */ (chain).state[(p + 1) & 1]);
        gl.uniform1i(locs.clPass, p);
        gl.drawArrays(gl.TRIANGLES, 0, 6 * l.tiles);
      });
      if (chain) {
        gl.bindFramebuffer(gl.FRAMEBUFFER, chain.header);
        gl.colorMask(true, false, false, false); // the count alone: the depths and entry 0 stay
        gl.useProgram(countProgram);
        bind(countLocs, chain.state[0], chain.state[1]);
        gl.drawArrays(gl.TRIANGLES, 0, 6 * l.tiles);
        gl.colorMask(true, true, true, true); // the passes' base state (gl/state.js baseState)
      }
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      gl.bindVertexArray(null);
    },
    dispose() {
      release();
      for (const p of Object.values(programs)) tracker.release(p.program);
      tracker.release(countProgram);
      tracker.release(vao);
    },
  };
}
