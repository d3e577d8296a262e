// Pass lightRaster: every visible light draws one quad into the tile-mask atlas (its tile
// rectangle, trimmed per tile by a sphere-vs-tile-cone test) and one into the slice-mask atlas
// (its slice range). ONE/ONE blending of distinct powers of two is an exact bitwise OR because
// each (light, texel) pair is written at most once; src/selfTest.js checks that on the device.

import { buildProgram } from '../src/gl/program.js';
import { bindTextures } from '../src/gl/state.js';
import { applyFrame, locate, targetSet } from '../src/gl/uniforms.js';

/**
 * @param {WebGL2RenderingContext} gl
 * @param {import('./lightBounds.js').PassContext & {mask: import('../src/layout.js').MaskFormatInfo}} ctx
 */
export function createLightRasterPass(gl, ctx) {
  const { res, mask } = ctx;
  /** @param {boolean} slice */
  const build = (slice) => buildProgram(gl, res, {
    pass: 'lightRaster', vert: 'lightRaster.vert', frag: slice ? 'sliceMask.frag' : 'tileMask.frag',
    sources: ctx.sources, defines: { ...ctx.defines, CL_SLICE_MASK: slice },
  });
  const programs = [build(false), build(true)];
  const locs = programs.map((p) => locate(gl, p, ['clBounds', 'clRasterLayout', 'clTarget', 'clTileDepth', 'clSlicingTex']));
  const vao = res.vertexArray();
  const targets = targetSet(gl, res);

  return {
    /** tile-mask atlas texture */
    get tileMask() { return targets.list[0].tex; },
    /** slice-mask atlas texture */
    get sliceMask() { return targets.list[1].tex; },
    /** @param {import('../src/layout.js').Layout} L */
    resize(L) {
      targets.release();
      targets.add(mask.internalFormat, L.tileMask.width, L.tileMask.height, [L.tileMask.perRow, L.tilesX, L.tilesY, 0]);
      targets.add(mask.internalFormat, L.sliceMask.width, L.sliceMask.height, [L.sliceMask.perRow, L.slices, 1, 0]);
    },
    /**
     * @param {import('../src/gl/uniforms.js').FrameUniforms} u @param {WebGLTexture} bounds @param {number} count
     * @param {{tileDepth: WebGLTexture, slicing: WebGLTexture}} depth (depth culling)
     */
    run(u, bounds, count, depth) {
      gl.bindVertexArray(vao);
      gl.blendEquation(gl.FUNC_ADD);
      gl.blendFunc(gl.ONE, gl.ONE);
      targets.list.forEach((t, k) => {
        gl.bindFramebuffer(gl.FRAMEBUFFER, t.fb);
        gl.viewport(0, 0, t.w, t.h);
        gl.disable(gl.BLEND);
        gl.clearBufferfv(gl.COLOR, 0, [0, 0, 0, 0]);
        gl.enable(gl.BLEND);
        gl.useProgram(programs[k]);
        applyFrame(gl, locs[k], u);
        bindTextures(gl, [[locs[k].clBounds, bounds], [locs[k].clTileDepth, depth.tileDepth], [locs[k].clSlicingTex, depth.slicing]]);
        gl.uniform4iv(locs[k].clRasterLayout, t.layout);
        gl.uniform2f(locs[k].clTarget, t.w, t.h);
        gl.drawArrays(gl.TRIANGLES, 0, 6 * count);
      });
      gl.disable(gl.BLEND);
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      gl.bindVertexArray(null);
    },
    dispose() {
      targets.release();
      for (const o of [...programs, vao]) res.release(o);
    },
  };
}
