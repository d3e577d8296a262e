// Debug readback of what the GPU built this frame: cluster records, light bounds, the depth
// ranges of depth-aware culling. All asynchronous (GPU copy, fence, poll), never a stall.

import { StateError } from '../gl/errors.js';
import { BOUNDS_FLOATS } from '../passes/layout.js';
import { decodeBounds, decodeRecords, readBufferAsync, readTargetAsync } from '../passes/readback.js';

/**
 * @typedef {object} FrameState
 * @property {ReturnType<typeof import('../passes/pipeline.js').createPipeline>} pipe
 * @property {import('./reference/grid.js').Grid | null} grid
 * @property {import('../passes/layout.js').Layout | null} layout
 * @property {number} capacity
 * @property {'gpu' | 'cpu'} culling
 * @property {number} frame
 * @property {number} lightCount
 * @property {Uint32Array | null} cpuRecordWords
 */

/**
 * The readback methods of the public object.
 * @param {WebGL2RenderingContext} gl @param {import('../gl/tracker.js').Tracker} tracker
 * @param {() => FrameState} state @param {() => void} alive
 */
export function debugReadback(gl, tracker, state, alive) {
  /** @param {string} what */
  const current = (what) => {
    alive();
    const s = state();
    if (!s.grid || !s.layout) throw new StateError(`${what}: call update() first`);
    return /** @type {FrameState & {grid: import('./reference/grid.js').Grid, layout: import('../passes/layout.js').Layout}} */ (s);
  };
  return {
    /**
     * This frame's cluster records: counts, index lists (up to capacity) and statistics.
     * @returns {Promise<ReturnType<typeof decodeRecords> & {grid: import('./reference/grid.js').Grid, frame: number, lightCount: number}>}
     */
    async readClusters() {
      const s = current('readClusters');
      const g = s.grid, layout = s.layout, bytes = g.clusterCount * layout.recordTexels * 16;
      const words = s.cpuRecordWords ? s.cpuRecordWords.slice(0, bytes / 4)
        : s.lightCount === 0 ? new Uint32Array(bytes / 4)
          : await readBufferAsync(gl, tracker, /** @type {WebGLBuffer} */ (s.pipe.recordsBuffer), bytes);
      return { ...decodeRecords(words, g.clusterCount, layout.recordTexels, s.capacity), grid: g, frame: s.frame, lightCount: s.lightCount };
    },

    /**
     * This frame's light bounds: per light the view-space bounding sphere (radius with the GPU
     * margins), tile rectangle and slice range, or visible=false.
     * @returns {Promise<{visible: boolean, sphere: number[], rect: number[], slices: number[]}[]>}
     */
    async readBounds() {
      const s = current('readBounds');
      if (s.culling === 'cpu') throw new StateError('readBounds: culling is "cpu", the bounds pass did not run');
      if (s.lightCount === 0) return [];
      return decodeBounds(await readBufferAsync(gl, tracker, s.pipe.boundsBuffer, s.lightCount * BOUNDS_FLOATS * 4), s.lightCount);
    },

    /**
     * Depth-aware culling: per tile (nearest, farthest, pixels with geometry, pixels without)
     * and the slicing the GPU chose ({sliceNear, sliceScale, far}).
     * @returns {Promise<{tiles: Float32Array, slicing: {sliceNear: number, sliceScale: number, far: number}}>}
     */
    async readDepthBounds() {
      const s = current('readDepthBounds');
      const fbs = s.pipe.depthFramebuffers;
      if (!fbs[0]) throw new StateError('readDepthBounds: create with depthCulling "behind" or "range"');
      const tiles = new Float32Array((await readTargetAsync(gl, tracker, fbs[0], s.layout.tilesX, s.layout.tilesY)).buffer);
      const sl = new Float32Array((await readTargetAsync(gl, tracker, /** @type {WebGLFramebuffer} */ (fbs[1]), 1, 1)).buffer);
      return { tiles, slicing: { sliceNear: sl[0], sliceScale: sl[1], far: sl[3] } };
    },
  };
}
