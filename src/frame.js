// One frame's inputs: the camera, checked, and the uniform values filled once per update() from
// the grid, the layout and the light count.

import * as check from './check.js';
import { nearFarFromProjection, projectionParams } from './grid.js';

/**
 * Check an update() camera; near/far come from the matrix where it is a standard perspective.
 * @param {unknown} camera
 * @returns {{view: ArrayLike<number>, projection: ArrayLike<number>, near: number, far: number,
 *            depth: import('../passes/depthBounds.js').DepthInput | null}}
 */
export function checkCamera(camera) {
  /** @type {{view?: unknown, projection?: unknown, near?: number, far?: number, depth?: unknown}} */
  const c = check.options('update camera', camera, { view: undefined, projection: undefined, near: undefined, far: undefined, depth: undefined });
  const view = check.vec('camera.view', c.view, 16);
  const projection = check.vec('camera.projection', c.projection, 16);
  projectionParams(projection); // a projection we cannot use says so before anything else
  let near = c.near, far = c.far;
  if (near === undefined || far === undefined) {
    const nf = nearFarFromProjection(projection);
    if (!nf) throw new RangeError('camera: near/far cannot be read from this projection (infinite far, reversed or [0,1] depth?): pass camera.near and camera.far');
    near = near === undefined ? nf.near : near;
    far = far === undefined ? nf.far : far;
  }
  /** @type {any} */ let depth = null;
  if (c.depth !== undefined && c.depth !== null) {
    depth = check.options('camera.depth', c.depth, { texture: undefined, clearDepth: 1, zeroToOne: false });
    if (!(depth.texture instanceof WebGLTexture)) throw new TypeError(`camera.depth.texture=${check.show(depth.texture)}, must be a WebGLTexture (depth of the shaded viewport)`);
    check.num('camera.depth.clearDepth', depth.clearDepth, 0, 1);
    check.bool('camera.depth.zeroToOne', depth.zeroToOne);
  }
  return { view, projection, near, far, depth };
}

/**
 * @param {import('./gl/uniforms.js').FrameUniforms} u
 * @param {import('./grid.js').Grid} g @param {import('./layout.js').Layout} L
 * @param {ArrayLike<number>} view world (relative to the origin) to view, column-major
 * @param {number} count
 */
export function fillFrame(u, g, L, view, count) {
  u.clGrid.set([g.tilesX, g.tilesY, g.slices, g.tileSize]);
  u.clScreen.set([g.width, g.height, g.near, g.far]);
  u.clSlicing.set([g.sliceNear, g.sliceScale, Math.log2(g.sliceNear), 0]);
  u.clProj.set([g.proj.p00, g.proj.p11, g.proj.p02, g.proj.p12]);
  u.clView.set(view);
  const words = Math.ceil(count / L.bitsPerTexel);
  u.clCounts.set([count, words, Math.ceil(words / 32), g.lodPixels]);
  u.clMaskLayout.set([L.tileMask.perRow, L.sliceMask.perRow, L.tileOcc.perRow, L.sliceOcc.perRow]);
  u.clRecordLayout.set([L.recordsPerRow, 0, 0, 0]);
}
