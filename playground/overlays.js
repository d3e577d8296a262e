// Overlays drawn over any view: the tile grid, and light volume outlines read from the light
// store texture (so they show what the culling sees, for CPU and GPU lights alike).

import * as twgl from 'twgl.js';
import { LIGHT_TEXELS, LIGHTS_PER_ROW, POINT_MARK } from 'webgl-clustered-lights';
import { program } from './render.js';
import COLOUR_FS from './glsl/colour.frag?raw';
import FULLSCREEN_VS from './glsl/fullscreen.vert?raw';
import GRID_FS from './glsl/grid.frag?raw';
import VOLUMES_VS from './glsl/volumes.vert?raw';

/** Outlines are drawn for at most this many lights (each is 240 line vertices). */
export const MAX_OUTLINED = 4096;
const VERTS_PER_LIGHT = 3 * 40 * 2;

/** @param {WebGL2RenderingContext} gl */
export function createOverlays(gl) {
  const grid = program(gl, 'tile grid (playground/glsl/grid.frag)', [FULLSCREEN_VS, GRID_FS]);
  const volumes = program(gl, 'light volumes (playground/glsl/volumes.vert)',
    [VOLUMES_VS.replace('precision highp float;', `precision highp float;\n#define PL_LIGHTS_PER_ROW ${LIGHTS_PER_ROW}\n#define PL_LIGHT_TEXELS ${LIGHT_TEXELS}\n#define PL_POINT_MARK ${POINT_MARK.toFixed(1)}`), COLOUR_FS]);
  const empty = gl.createVertexArray();

  return {
    /** @param {number} tile */
    drawGrid(tile) {
      gl.useProgram(grid.program);
      twgl.setUniforms(grid, { uTile: tile, uColour: [1, 1, 1, 0.35] });
      gl.enable(gl.BLEND);
      gl.blendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA);
      gl.bindVertexArray(empty);
      gl.drawArrays(gl.TRIANGLES, 0, 3);
      gl.bindVertexArray(null);
      gl.disable(gl.BLEND);
    },

    /**
     * Outline the first min(count, MAX_OUTLINED) lights, depth-tested against the scene.
     * @param {WebGLTexture} lightsTexture @param {ArrayLike<number>} viewProj @param {number} count
     */
    drawVolumes(lightsTexture, viewProj, count) {
      const n = Math.min(count, MAX_OUTLINED);
      if (!n) return;
      gl.useProgram(volumes.program);
      twgl.setUniforms(volumes, { clLights: lightsTexture, uViewProj: viewProj, uAlpha: 0.6 });
      gl.enable(gl.DEPTH_TEST);
      gl.depthMask(false);
      gl.enable(gl.BLEND);
      gl.blendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA);
      gl.bindVertexArray(empty);
      gl.drawArraysInstanced(gl.LINES, 0, VERTS_PER_LIGHT, n);
      gl.bindVertexArray(null);
      gl.disable(gl.BLEND);
      gl.depthMask(true);
      gl.disable(gl.DEPTH_TEST);
    },

    dispose() {
      gl.deleteProgram(grid.program);
      gl.deleteProgram(volumes.program);
      gl.deleteVertexArray(empty);
    },
  };
}
