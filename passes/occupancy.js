// Pass occupancy: summarise each mask atlas into one bit per non-empty word (R32UI, 32 words per
// texel), so that compaction and the overflow fallback skip empty words instead of fetching
// every word of every cluster. With `enabled: false` it keeps 1x1 placeholders and does nothing.
// A frame whose lights fill at most OCCUPANCY_MIN_WORDS words does not run it (src/frame.js
// writes 0 as the occupancy atlases' blocks per row, and glsl/masks.glsl then takes every word):
// so few words leave little to skip, and each pass costs llvmpipe a fixed 0.1-0.2 ms (Firefox,
// 256 plaza lights: the frame 7.1 -> 6.7 ms; docs/benchmark.md).

import { buildProgram } from '../gl/program.js';
import { bindTextures } from '../gl/textures.js';
import { frameLocations } from './frame.js';
import { passShell } from './fullscreen.js';

/**
 * Active mask words up to which a frame has no occupancy: the pass does not run and the loops
 * take every word (glsl/masks.glsl).
 */
export const OCCUPANCY_MIN_WORDS = 3;

/**
 * @param {WebGL2RenderingContext} gl
 * @param {import('./frame.js').PassContext & {enabled: boolean}} ctx
 */
export function createOccupancyPass(gl, ctx) {
  const { tracker } = ctx;
  const program = ctx.enabled ? buildProgram(gl, tracker, {
    pass: 'occupancy', vert: 'fullscreen.vert', frag: 'occupancy.frag', sources: ctx.sources, defines: ctx.defines,
  }) : null;
  const locs = program ? frameLocations(gl, program, ['clSource', 'clSourceUp', 'clSplit', 'clOccLayout']) : {};
  const shell = passShell(gl, tracker), { targets } = shell;

  return {
    get tileOcc() { return targets.list[0].tex; },
    get sliceOcc() { return targets.list[1].tex; },
    /** @param {import('./layout.js').Layout} layout */
    resize(layout) {
      targets.release();
      if (!program) { // placeholders keep the samplers valid
        for (let k = 0; k < 2; k++) targets.add(gl.R32UI, 1, 1, [0, 0, 0, 0], false);
        return;
      }
      targets.add(gl.R32UI, layout.tileOcc.width, layout.tileOcc.height, [layout.tileMask.perRow, layout.tileOcc.perRow, layout.tilesX, layout.tilesY]);
      targets.add(gl.R32UI, layout.sliceOcc.width, layout.sliceOcc.height, [layout.sliceMask.perRow, layout.sliceOcc.perRow, layout.sliceBlock, 1]);
    },
    /**
     * @param {import('../glsl/frameUniforms.js').FrameUniforms} u
     * @param {WebGLTexture} tileMask @param {WebGLTexture} sliceMask @param {WebGLTexture} sliceLevels the coarser slice levels
     * @param {number} fineSlices where the coarser levels start in a slice block
     */
    run(u, tileMask, sliceMask, sliceLevels, fineSlices) {
      if (!program) return;
      /** @type {[WebGLTexture, WebGLTexture, number][]} */
      const levels = [[tileMask, tileMask, 1 << 30], [sliceMask, sliceLevels, fineSlices]];
      levels.forEach(([src, up, split], k) => shell.draw(k, program, locs, u, (t) => {
        bindTextures(gl, [[locs.clSource, src], [locs.clSourceUp, up]]);
        gl.uniform1i(locs.clSplit, split);
        gl.uniform4iv(locs.clOccLayout, t.layout);
      }));
      shell.end();
    },
    dispose() { shell.dispose(program); },
  };
}
