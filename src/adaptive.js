// The grid controller: what the module picks when tileSize or maxLightsPerCluster is 'auto' (the
// defaults). It starts from the viewport and then follows the lights, from the record statistics
// the GPU reduces every frame and hands back a few frames later (passes/stats.js): no readback
// waits, and a decision never depends on the frame it is applied to. Every grid gives exact
// lists; the controller only trades compaction work against shading work.
//   capacity  grows to hold the fullest cluster (with a quarter to spare) as soon as one
//             overflows, and shrinks when the clusters have stayed far below it for a while;
//   tile size starts at about 1/30 of the viewport's geometric mean size, then halves where the
//             clusters hold many lights and doubles where they hold few, within [4, 64] px.

import { MAX_PASS_LAYERS, layerCapacity } from '../passes/layout.js';

/** The smallest automatic capacity: one compaction pass of 8 layers. */
export const MIN_AUTO_CAPACITY = layerCapacity(MAX_PASS_LAYERS * 4 - 3);
/** Mean lights per non-empty cluster the tile size aims between. */
const LIGHTS_PER_CLUSTER = [4, 32];
/** Observations in a row that must agree before the grid coarsens (growing is immediate). */
const PATIENCE = 8;

/** The tile size an automatic grid starts with for a viewport. @param {number} w @param {number} h */
export function startTileSize(w, h) {
  return Math.min(64, Math.max(4, Math.round(Math.sqrt(w * h) / 30)));
}

/**
 * @param {{tileSize: number | 'auto', capacity: number | 'auto', maxCapacity: number}} o
 */
export function createGridController(o) {
  const autoTile = o.tileSize === 'auto', autoCap = o.capacity === 'auto';
  let tileSize = autoTile ? 8 : /** @type {number} */ (o.tileSize);
  let capacity = autoCap ? MIN_AUTO_CAPACITY : /** @type {number} */ (o.capacity);
  let seen = -1, roomy = 0, sparse = 0;

  return {
    /** Does the controller ever change the grid (and so need the record statistics)? */
    adaptive: autoTile || autoCap,
    get tileSize() { return tileSize; },
    get capacity() { return capacity; },
    /** Go back to a grid (the one chosen could not be laid out). @param {number} t @param {number} c */
    restore(t, c) { tileSize = t; capacity = c; },
    /** The tile size for a new viewport size. @param {number} w @param {number} h */
    forViewport(w, h) {
      if (autoTile) tileSize = startTileSize(w, h);
      seen = -1;
      return tileSize;
    },
    /**
     * Statistics of a recent frame (or null). Returns true when tileSize or capacity changed.
     * @param {import('../passes/stats.js').RecordStats | null} s
     */
    observe(s) {
      if (!s || s.frame === seen) return false;
      seen = s.frame;
      let changed = false;
      if (autoCap) {
        if (s.maxPerCluster > capacity) {
          capacity = Math.min(o.maxCapacity, layerCapacity(Math.ceil(s.maxPerCluster * 1.25)));
          roomy = 0;
          changed = true;
        } else if (capacity > MIN_AUTO_CAPACITY && s.maxPerCluster * 4 < capacity && ++roomy >= PATIENCE) {
          capacity = Math.max(MIN_AUTO_CAPACITY, layerCapacity(2 * s.maxPerCluster));
          roomy = 0;
          changed = true;
        }
      }
      if (autoTile && s.nonEmpty > 0) {
        const mean = s.pairs / s.nonEmpty;
        if (mean > LIGHTS_PER_CLUSTER[1] && tileSize > 4) {
          tileSize = Math.max(4, Math.round(tileSize / 2));
          sparse = 0;
          changed = true;
        } else if (mean < LIGHTS_PER_CLUSTER[0] && tileSize < 64 && ++sparse >= PATIENCE) {
          tileSize = Math.min(64, tileSize * 2);
          sparse = 0;
          changed = true;
        }
      }
      return changed;
    },
  };
}
