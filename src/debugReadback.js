// Debug readback of what the GPU built this frame: cluster records, light bounds, the tiles of
// depth-aware culling. All asynchronous (GPU copy, fence, poll), never a stall.

import { StateError } from '../gl/errors.js';
import { BOUNDS_FLOATS } from '../passes/layout.js';
import { lightInSlot } from './lightOrder.js';
import { decodeBounds, decodeRecords, decodeTiles, readBufferAsync, readRecordsAsync, readTargetAsync } from '../passes/readback.js';

/**
 * @typedef {object} FrameState
 * @property {ReturnType<typeof import('../passes/pipeline.js').createPipeline>} pipe
 * @property {import('./reference/grid.js').Grid | null} grid
 * @property {import('../passes/layout.js').Layout | null} layout
 * @property {number} capacity
 * @property {'gpu' | 'cpu'} culling
 * @property {boolean} depthCulling
 * @property {number} frame
 * @property {number} lightCount
 * @property {Int32Array | null} order the light in each slot below its length (slot -> index), or null: slot = index
 * @property {Uint32Array | null} cpuRecordWords
 */

/**
 * The records hold slots (src/lightStore.js): turn each list into the lights' indices, ascending,
 * each entry's parts mask moved with it.
 * @param {number[][]} lists @param {number[][]} parts @param {Int32Array} order slot -> index below its length
 */
function toIndices(lists, parts, order) {
  lists.forEach((list, c) => {
    const pairs = list.map((slot, k) => [lightInSlot(order, slot), parts[c][k]]).sort((a, b) => a[0] - b[0]);
    lists[c] = pairs.map((e) => e[0]);
    parts[c] = pairs.map((e) => e[1]);
  });
}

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
  /** @param {FrameState & {layout: import('../passes/layout.js').Layout}} s */
  const readTiles = async (s) => {
    const fb = s.pipe.tilesFramebuffer;
    if (!s.depthCulling || !fb) return null;
    return decodeTiles(await readTargetAsync(gl, tracker, fb, s.layout.tilesX, s.layout.tilesY), s.layout.tiles);
  };
  return {
    /**
     * This frame's cluster records: counts, index lists (up to capacity), each entry's mask of
     * the tile's parts (passes/layout.js TILE_PARTS) and statistics, by cluster index
     * (src/reference/grid.js), and with depth-aware culling what each tile serves.
     * @returns {Promise<ReturnType<typeof decodeRecords> & {grid: import('./reference/grid.js').Grid, frame: number, lightCount: number,
     *   tiles: import('./reference/grid.js').TileClusters[] | null}>}
     */
    async readClusters() {
      const s = current('readClusters');
      const g = s.grid, layout = s.layout;
      // Both copies are issued now, before any await: the records, the tiles and s.order (the
      // slot -> index order the lists are mapped with) then all belong to the last update(), even
      // if the application runs another frame while the fences are polled.
      const tilesRead = s.culling === 'cpu' ? null : readTiles(s);
      const wordsRead = s.cpuRecordWords ? s.cpuRecordWords
        : s.lightCount === 0 ? new Uint32Array(layout.clusters * layout.recordLayers * 4)
          : readRecordsAsync(gl, tracker, /** @type {WebGLTexture} */ (s.pipe.records), layout);
      const [tiles, words] = await Promise.all([tilesRead, wordsRead]);
      const used = tiles ? { tiles: layout.tiles, n: (/** @type {number} */ t) => tiles[t].n } : undefined;
      const rec = decodeRecords(words, layout.clusters, layout.recordLayers, s.capacity, used);
      if (s.order) toIndices(rec.lists, rec.parts, s.order);
      return { ...rec, grid: g, frame: s.frame, lightCount: s.lightCount, tiles };
    },

    /**
     * This frame's light bounds: per light the view-space bounding sphere (radius with the GPU
     * margins), tile rectangle and fine-slice range, or visible=false.
     * @returns {Promise<{visible: boolean, sphere: number[], rect: number[], slices: number[]}[]>}
     */
    async readBounds() {
      const s = current('readBounds');
      if (s.culling === 'cpu') throw new StateError('readBounds: culling is "cpu", the bounds pass did not run');
      if (s.lightCount === 0) return [];
      const bySlot = decodeBounds(await readBufferAsync(gl, tracker, s.pipe.boundsBuffer, s.lightCount * BOUNDS_FLOATS * 4), s.lightCount);
      const order = s.order;
      if (!order) return bySlot;
      const byIndex = new Array(bySlot.length);
      bySlot.forEach((b, slot) => { byIndex[lightInSlot(order, slot)] = b; });
      return byIndex;
    },

    /**
     * Depth-aware culling: what each tile's lists serve this frame ({lo, hi, s0, s1, m, n} per
     * tile, index tx + tilesX * ty; src/reference/grid.js tileClusters).
     * @returns {Promise<{tiles: import('./reference/grid.js').TileClusters[]}>}
     */
    async readDepthBounds() {
      const s = current('readDepthBounds');
      if (!s.depthCulling) throw new StateError('readDepthBounds: this object was created with depthCulling "off"');
      return { tiles: /** @type {import('./reference/grid.js').TileClusters[]} */ (await readTiles(s)) };
    },
  };
}
