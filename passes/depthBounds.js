// Pass depthBounds (depth-aware culling): reduce the application's depth texture, one fragment
// per tile, to what the tile's lists serve (glsl/tiles.glsl: view depths, fine slices, clusters)
// in an RGBA32UI texture (integer render targets need no extension); nothing is read back.
// Disabled, it keeps a 1x1 placeholder (the programs then read the plain tile from constants).

import { buildProgram } from '../gl/program.js';
import { bindTextures } from '../gl/textures.js';
import { frameLocations } from './frame.js';
import { passShell } from './fullscreen.js';

/**
 * The depth input of one frame, checked by src/frame.js.
 * @typedef {{texture: WebGLTexture, clearDepth: number, zeroToOne: boolean, bits: number}} DepthInput
 */

/**
 * @param {WebGL2RenderingContext} gl
 * @param {import('./frame.js').PassContext & {enabled: boolean}} ctx
 */
export function createDepthBoundsPass(gl, ctx) {
  const { tracker } = ctx;
  const program = ctx.enabled ? buildProgram(gl, tracker, { pass: 'depthBounds', vert: 'fullscreen.vert', frag: 'depthTiles.frag', sources: ctx.sources, defines: ctx.defines }) : null;
  const locs = program ? frameLocations(gl, program, ['clDepth', 'clDepthParams', 'clDepthValid']) : {};
  const shell = passShell(gl, tracker), { targets } = shell;
  // Without a depth the tiles are plain; once written so, frames without a depth skip the pass.
  let plain = false;

  return {
    /** what each tile's lists serve (glsl/tiles.glsl) */
    get tiles() { return targets.list[0].tex; },
    /** its framebuffer, for debug readback (null when disabled) */
    get framebuffer() { return targets.list[0].fb; },
    /** @param {import('./layout.js').Layout} layout */
    resize(layout) {
      targets.release();
      targets.add(gl.RGBA32UI, ctx.enabled ? layout.tilesX : 1, ctx.enabled ? layout.tilesY : 1, [0, 0, 0, 0], ctx.enabled);
      plain = false;
    },
    /**
     * @param {import('../glsl/frameUniforms.js').FrameUniforms} u the frame (its clProjZ turns depth into view depth)
     * @param {DepthInput | null} depth
     */
    run(u, depth) {
      if (!program || (!depth && plain)) return;
      plain = !depth;
      shell.draw(0, program, locs, u, () => {
        gl.uniform1i(locs.clDepthValid, depth ? 1 : 0);
        bindTextures(gl, [[locs.clDepth, depth ? depth.texture : null]]);
        // Half a step of the depth buffer each way, and at least 8 float32 ulps at 1: a fragment's
        // depth rebuilt from its position differs from the rasterized one by a few ulps.
        gl.uniform4f(locs.clDepthParams, depth ? depth.clearDepth : 1, depth && depth.zeroToOne ? 1 : 0, Math.max(2 ** -((depth ? depth.bits : 16) + 1), 2 ** -21), 0);
      });
      gl.bindTexture(gl.TEXTURE_2D, null);
      shell.end();
    },
    dispose() { shell.dispose(program); },
  };
}
