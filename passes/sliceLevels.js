// Pass sliceLevels: the slice masks of the coarser levels (runs of 2 and 4 fine slices), ORed
// from the fine ones the lightRaster pass drew (glsl/sliceLevels.frag). One fragment per level
// texel of the slice-mask atlas: far cheaper than drawing every light's range at every level
// (two quads more per light: measured +8 ms at 4,096 lights in SwiftShader, where each triangle
// costs its setup).

import { buildProgram } from '../gl/program.js';
import { bindTextures } from '../gl/textures.js';
import { frameLocations } from './frame.js';
import { passShell } from './fullscreen.js';

/**
 * @param {WebGL2RenderingContext} gl
 * @param {import('./frame.js').PassContext & {mask: import('./layout.js').MaskFormatInfo}} ctx
 */
export function createSliceLevelsPass(gl, ctx) {
  const { tracker } = ctx;
  const program = buildProgram(gl, tracker, { pass: 'sliceLevels', vert: 'fullscreen.vert', frag: 'sliceLevels.frag', sources: ctx.sources, defines: ctx.defines });
  const locs = frameLocations(gl, program, ['clSliceMask']);
  const shell = passShell(gl, tracker), { targets } = shell;
  return {
    /** levels 1.. of the slice masks, in the slice-mask atlas's layout (glsl/masks.glsl) */
    get texture() { return targets.list[0].tex; },
    /** @param {import('./layout.js').Layout} layout */
    resize(layout) {
      targets.release();
      targets.add(ctx.mask.internalFormat, layout.sliceMask.width, layout.sliceMask.height, [0, 0, 0, 0]);
    },
    /** @param {import('../glsl/frameUniforms.js').FrameUniforms} u @param {WebGLTexture} sliceMask level 0 */
    run(u, sliceMask) {
      shell.draw(0, program, locs, u, () => bindTextures(gl, [[locs.clSliceMask, sliceMask]]));
      shell.end();
    },
    dispose() { shell.dispose(program); },
  };
}
