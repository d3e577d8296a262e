// The grid controller: what the module picks when tileSize or maxLightsPerCluster is 'auto' (the
// defaults). The tile size follows the viewport; the capacity follows the lights, from the record
// statistics the GPU reduces every 8th frame and hands back a few frames later (passes/stats.js): no
// readback waits, and a decision never depends on the frame it is applied to. Every grid gives
// exact lists; the controller only trades compaction work against shading work.
//   tile size  round((width * height)^(1/4)) pixels, within [4, 64]: 15 at 320x180, 31 at
//              1280x720. Measured (npm run profile, plaza, depth pre-pass, Chromium/SwiftShader):
//              at 320x180, 4,096 lights, frames of 177/175/169/170 ms at 8/12/16/24 px tiles;
//              16,384 lights 847/733/742 ms at 8/16/32 px; 1,024 lights 67/59/65 ms; at 1280x720,
//              4,096 lights 1,078/1,116/1,268/1,335 ms at 24/32/48/64 px. Shading grows with the
//              pixels and compaction with the tiles, so the best tile grows slower than the
//              viewport. It does not follow the light density: smaller tiles where lights are dense
//              shorten the lists, but compaction then costs more than the shading saves (16,384
//              lights above: 8 px is the slowest).
//   capacity   grows to hold the fullest cluster (with a quarter to spare) as soon as one
//              overflows, and shrinks when the clusters have stayed far below it for a while.

import { MAX_PASS_LAYERS, layerCapacity } from '../passes/layout.js';

/** The smallest automatic capacity: one compaction pass of 8 layers. */
export const MIN_AUTO_CAPACITY = layerCapacity(MAX_PASS_LAYERS * 4 - 3);
/** Observations in a row that must agree before the capacity shrinks (growing is immediate). */
const PATIENCE = 8;

/** The tile size of an automatic grid for a viewport (see the top of this file). @param {number} w @param {number} h */
export function autoTileSize(w, h) {
  return Math.min(64, Math.max(4, Math.round(Math.sqrt(Math.sqrt(w * h)))));
}

/**
 * @param {{tileSize: number | 'auto', capacity: number | 'auto', maxCapacity: number}} o
 */
export function createGridController(o) {
  const autoTile = o.tileSize === 'auto', autoCap = o.capacity === 'auto';
  let tileSize = autoTile ? 8 : /** @type {number} */ (o.tileSize);
  let capacity = autoCap ? MIN_AUTO_CAPACITY : /** @type {number} */ (o.capacity);
  let seen = -1, roomy = 0;

  return {
    /** Does the controller change the grid between resizes (and so need the record statistics)? */
    adaptive: autoCap,
    get tileSize() { return tileSize; },
    get capacity() { return capacity; },
    /** Go back to a grid (the one chosen could not be laid out). @param {number} t @param {number} c */
    restore(t, c) { tileSize = t; capacity = c; },
    /** The tile size for a new viewport size. @param {number} w @param {number} h */
    forViewport(w, h) {
      if (autoTile) tileSize = autoTileSize(w, h);
      seen = -1;
      return tileSize;
    },
    /**
     * Statistics of a recent frame (or null). Returns true when the capacity changed.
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
      return changed;
    },
  };
}
