// Pass lightRaster: every visible light draws one triangle over its tile rectangle in the
// tile-mask atlas (trimmed per tile by a sphere-vs-tile-cone test) and one over its fine-slice
// range in the slice-mask atlas (passes/sliceLevels.js derives the coarser levels); the
// fragments of a triangle outside its rectangle are discarded (glsl/maskQuad.glsl). ONE/ONE
// blending of distinct powers of two is an exact bitwise OR because each (light, texel) pair is
// written at most once; maskSelfTest.js checks that on the device with this pass's own triangle
// code (glsl/maskQuad.glsl).

import { buildProgram } from '../gl/program.js';
import { bindTextures } from '../gl/textures.js';
import { applyFrame, frameLocations } from './frame.js';
import { passShell } from './fullscreen.js';

/**
 * @param {WebGL2RenderingContext} gl
 * @param {import('./frame.js').PassContext & {mask: import('./layout.js').MaskFormatInfo}} ctx
 */
export function createLightRasterPass(gl, ctx) {
  const { tracker, mask } = ctx;
  /** @param {boolean} slice */
  const build = (slice) => buildProgram(gl, tracker, {
    pass: 'lightRaster', vert: 'lightRaster.vert', frag: slice ? 'sliceMask.frag' : 'tileMask.frag',
    sources: ctx.sources, defines: { ...ctx.defines, CL_SLICE_MASK: slice },
  });
  const programs = [build(false), build(true)];
  const locs = programs.map((p) => frameLocations(gl, p, ['clBounds', 'clRasterLayout', 'clTarget']));
  const shell = passShell(gl, tracker), { vao, targets } = shell;

  return {
    /** tile-mask atlas texture */
    get tileMask() { return targets.list[0].tex; },
    /** slice-mask atlas texture */
    get sliceMask() { return targets.list[1].tex; },
    /** @param {import('./layout.js').Layout} layout */
    resize(layout) {
      targets.release();
      targets.add(mask.internalFormat, layout.tileMask.width, layout.tileMask.height, [layout.tileMask.perRow, layout.tilesX, layout.tilesY, 0]);
      targets.add(mask.internalFormat, layout.sliceMask.width, layout.sliceMask.height, [layout.sliceMask.perRow, layout.sliceBlock, 1, 0]);
    },
    /**
     * @param {import('../glsl/frameUniforms.js').FrameUniforms} u @param {WebGLTexture} bounds @param {number} count
     */
    run(u, bounds, count) {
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
        bindTextures(gl, [[locs[k].clBounds, bounds]]);
        gl.uniform4iv(locs[k].clRasterLayout, t.layout);
        gl.uniform2f(locs[k].clTarget, t.w, t.h);
        gl.drawArrays(gl.TRIANGLES, 0, 3 * count);
      });
      gl.disable(gl.BLEND);
      shell.end();
    },
    dispose() { shell.dispose(...programs); },
  };
}
