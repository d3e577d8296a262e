// One frame's preparation, CPU side: the camera checked, the grid made from the viewport and
// the camera, the frame uniforms filled, the change key that lets an unchanged frame skip every
// pass, and the features the forward shader's variant needs. No GL call happens here.

import { mat4 } from 'gl-matrix';
import * as check from './check.js';
import { makeGrid, nearFarFromProjection, projectionParams } from './reference/grid.js';
import { OCCUPANCY_MIN_WORDS } from '../passes/occupancy.js';

/**
 * Up to this many lights (or up to the capacity, where no cluster can overflow) the forward
 * variant may leave out the mask walk (CL_OVERFLOW 0): a fragment its record cannot serve walks
 * every light instead. In SwiftShader the walk's code costs every quad (a loop's body runs once
 * even where no lane enters it): without it the plaza's forward pass at 256 lights, 320x180, took
 * 10.2-10.5 ms against 13.0-17.6 (Chromium, interleaved rounds, docs/benchmark.md). The price
 * falls on fragments without a list: a glass pane in front of the depth walks every light (at
 * most max(capacity, this many); see docs/guide.md). Light LOD keeps the mask walk, whose masks
 * skip the lights LOD leaves out (walking every light would shade them).
 */
export const ALL_WALK_LIGHTS = 256;
/**
 * How far the frames of that variant widen the depths of each tile's lists, each way
 * (glsl/depthTiles.frag), when a program of createForwardProgram() exists to use it (other
 * programs keep the mask walk and would pay the longer lists for nothing).
 */
export const DEPTH_WIDEN = 1 / 16;

/**
 * Camera of one frame. near/far are read from a standard perspective matrix when omitted; pass
 * them for infinite-far or reversed-depth projections (far is then the slicing distance: depths
 * beyond it share the last slice, nothing is culled by it).
 * @typedef {object} Camera
 * @property {ArrayLike<number>} view world-to-view matrix (rigid), column-major
 * @property {ArrayLike<number>} projection perspective projection, column-major, clip w = -z_view
 * @property {number} [near]
 * @property {number} [far]
 * @property {{texture: WebGLTexture, clearDepth?: number, zeroToOne?: boolean, bits?: number, skipHidden?: boolean} | null} [depth]
 *   the shaded viewport's depth (with depthCulling): its texture, the value it was cleared to, whether it holds z_ndc in
 *   [0, 1], the bits its depth buffer holds (16 by default: the safe assumption; depthPrepass() says 24), and whether the
 *   forward chunk may read it while shading, to give fragments behind it no light (default false: your texture may be
 *   attached to the framebuffer you shade into, a feedback loop; depthPrepass() says true without MSAA)
 */

/**
 * @typedef {{view: ArrayLike<number>, projection: ArrayLike<number>, near: number, far: number,
 *            depth: import('../passes/depthBounds.js').DepthInput | null}} CheckedCamera
 */

/**
 * Check an update() camera; near/far come from the matrix where it is a standard perspective.
 * @param {unknown} camera @param {'auto' | 'off' | 'behind' | 'range'} depthCulling
 * @returns {CheckedCamera}
 */
export function checkCamera(camera, depthCulling) {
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
    depth = check.options('camera.depth', c.depth, { texture: undefined, clearDepth: 1, zeroToOne: false, bits: 16, skipHidden: false });
    if (!(depth.texture instanceof WebGLTexture)) throw new TypeError(`camera.depth.texture=${check.show(depth.texture)}, must be a WebGLTexture (depth of the shaded viewport)`);
    check.num('camera.depth.clearDepth', depth.clearDepth, 0, 1);
    check.bool('camera.depth.zeroToOne', depth.zeroToOne);
    check.int('camera.depth.bits', depth.bits, 8, 32);
    check.bool('camera.depth.skipHidden', depth.skipHidden);
    if (depthCulling === 'off') throw new TypeError('camera.depth: this clustered lighting was created with depthCulling "off"; create it with "auto" (the default), "range" or "behind" to use the scene depth');
  }
  return { view, projection, near, far, depth };
}

/**
 * The frame uniforms (glsl/frameUniforms.js) of a grid, a layout, a view and a light count.
 * @param {import('../glsl/frameUniforms.js').FrameUniforms} u
 * @param {import('./reference/grid.js').Grid} g @param {import('../passes/layout.js').Layout} layout
 * @param {ArrayLike<number>} view world (relative to the origin) to view, column-major
 * @param {number} count @param {import('../passes/depthBounds.js').DepthInput | null} depth
 * @returns {boolean} does the frame have occupancy (its lights fill more than OCCUPANCY_MIN_WORDS words)?
 */
function fillUniforms(u, g, layout, view, count, depth) {
  u.clGrid.set([g.tilesX, g.tilesY, g.slices, g.tileSize]);
  u.clScreen.set([g.width, g.height, g.near, g.far]);
  u.clSlicing.set([g.sliceNear, g.sliceScale, Math.log2(g.sliceNear), g.far]);
  u.clProj.set([g.proj.p00, g.proj.p11, g.proj.p02, g.proj.p12]);
  // The view's distance from the origin (glsl/tiles.glsl clBeyond's slack) and which way the
  // depth-buffer value grows with distance (clViewDepthFar), once per frame, not per fragment.
  u.clProjZ.set([g.proj.p22, g.proj.p23, Math.hypot(view[12], view[13], view[14]), g.proj.p23 < 0 ? 1 : -1]);
  u.clView.set(view);
  const words = Math.ceil(count / layout.bitsPerTexel);
  u.clCounts.set([count, words, Math.ceil(words / 32), g.lodPixels]);
  // (occupancy blocks per row 0: no occupancy this frame, the lights fill few words: glsl/masks.glsl)
  const occupied = words > OCCUPANCY_MIN_WORDS;
  u.clMaskLayout.set([layout.tileMask.perRow, layout.sliceMask.perRow, occupied ? layout.tileOcc.perRow : 0, occupied ? layout.sliceOcc.perRow : 0]);
  u.clRecordLayout.set([layout.tilesPerRow, layout.tileColumns, layout.capacity, 0]);
  // Half a step of the depth buffer, and at least 8 float32 ulps at 1: a fragment's depth rebuilt
  // from its position differs from the rasterized one by a few ulps (glsl/tiles.glsl).
  u.clDepthParams.set([depth ? depth.clearDepth : 1, depth && depth.zeroToOne ? 1 : 0, Math.max(2 ** -((depth ? depth.bits : 16) + 1), 2 ** -21), depth && depth.skipHidden ? 1 : 0]);
  return occupied;
}

/**
 * Prepare one update(): the grid, the uniforms (filled into `p.uniforms`), the change key and
 * the forward shader's features.
 * @param {{camera: CheckedCamera, size: number[], layout: import('../passes/layout.js').Layout, tileSize: number,
 *          sliceNear: number | null, lodPixels: number, origin: ArrayLike<number>, count: number, spots: boolean, capacity: number,
 *          cpu: boolean, managed: boolean, uniforms: import('../glsl/frameUniforms.js').FrameUniforms}} p managed: a
 *          program of createForwardProgram() is alive
 */
export function prepareFrame(p) {
  const c = p.camera;
  const grid = makeGrid({ width: p.size[0], height: p.size[1], tileSize: p.tileSize, slices: p.layout.slices, near: c.near, far: c.far, sliceNear: p.sliceNear, projection: c.projection, lodPixels: p.lodPixels });
  const view = mat4.translate(new Float64Array(16), /** @type {any} */ (c.view), /** @type {any} */ (p.origin));
  const u = p.uniforms;
  const occupancy = fillUniforms(u, grid, p.layout, view, p.count, c.depth);
  // Same camera, grid, lights and mode as the last frame: its lists are still right.
  const key = [...u.clGrid, ...u.clScreen, ...u.clSlicing, ...u.clProj, ...u.clProjZ, ...u.clView, ...u.clCounts, p.cpu ? 1 : 0];
  // The variant without the mask walk (ALL_WALK_LIGHTS), and its frames' widened depths (DEPTH_WIDEN).
  const overflow = p.lodPixels > 0 || p.count > Math.max(p.capacity, ALL_WALK_LIGHTS);
  const widen = overflow || !p.managed ? 0 : DEPTH_WIDEN;
  key.push(widen);
  /** @type {import('../passes/pipeline.js').Frame} */
  const frame = { uniforms: u, clusters: grid.clusterCount, count: p.count, depth: c.depth, widen, occupancy };
  return { grid, view, key, features: { spots: p.spots, overflow }, frame };
}

/** Are two change keys equal? @param {number[] | null} a @param {number[]} b */
export function sameKey(a, b) {
  return !!a && a.length === b.length && a.every((v, i) => v === b[i]);
}
