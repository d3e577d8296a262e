// The grid controller: what the module picks when tileSize or maxLightsPerCluster is 'auto' (the
// defaults). The tile size follows the viewport and how sparse the lights are; the capacity
// follows the fullest cluster. Both live on the record statistics the GPU reduces every 8th
// frame (or less often, where taking them is slow) and hands back a few frames later
// (passes/stats.js): no readback waits, and a decision never depends on the frame it is applied
// to. Every grid gives exact lists; the controller only trades compaction work against shading
// work.
//   tile size  round((width * height)^(1/4)) pixels, within [4, 64]: 15 at 320x180, 31 at
//              1280x720. Measured (npm run profile, plaza, depth pre-pass, Chromium/SwiftShader):
//              at 320x180, 4,096 lights, frames of 177/175/169/170 ms at 8/12/16/24 px tiles;
//              16,384 lights 847/733/742 ms at 8/16/32 px; 1,024 lights 67/59/65 ms; at 1280x720,
//              4,096 lights 1,078/1,116/1,268/1,335 ms at 24/32/48/64 px. Shading grows with the
//              pixels and compaction with the tiles, so the best tile grows slower than the
//              viewport. It does not shrink where lights are dense: smaller tiles there
//              shorten the lists, but compaction then costs more than the shading saves (16,384
//              lights above: 8 px is the slowest).
//              Where lights are sparse the tiles double: the records then hold fewer than
//              SPARSE_BELOW entries per non-empty cluster on average (2.2 at 256 plaza lights, 4.4
//              at 512, 8.8 at 1,024 on 15 px tiles at 320x180), and per-tile and per-cluster work
//              (compaction, the tiles' depths) outweighs the slightly longer lists. Measured at
//              256 lights, 30 px against 15 px tiles, three interleaved runs each: Chromium
//              15.8-16.0 against 16.4-19.5 ms, Firefox 7.9-8.4 against 8.9-9.1 ms; at 1,024
//              lights 15 px is as fast as any (Chromium 25.5 against 25.9-27.5 ms at 20-32 px, Firefox
//              12.0-12.6 ms for all: one run).
//              They go back above DENSE_ABOVE (measured on the doubled tiles: doubling raises
//              the mean, 1.28x on the plaza at 256 lights, 1.41x with the slices halved too). A
//              scene whose mean rises more than that gap allows (DENSE_ABOVE / SPARSE_BELOW)
//              comes back at once, and the rise it showed is remembered for the viewport: the
//              tiles double again only where the mean times that rise stays at or below
//              DENSE_ABOVE, so the grid does not flap. With a
//              fixed maxLightsPerCluster the tiles double only while the fullest cluster is at
//              most half the capacity, and come back when a cluster overflows.
//   slices     'auto': AUTO_SLICES (64), halved with the tiles where lights are sparse: a cluster
//              8 times the volume, not 4. Measured at 256 plaza lights on 30 px tiles (npm run
//              profile, two runs each): Chromium 14.9 / 15.4 ms at 32 slices against 15.5 / 16.0
//              at 64 (compaction 1.0 against 1.7-2.0 ms), Firefox 7.2 / 7.2 against 7.5 / 7.6; 24
//              slices no faster. Where the tiles stay at the viewport's size 64 slices are the best
//              (1,024 lights: docs/benchmark.md).
//   capacity   grows to hold the fullest cluster (with a quarter to spare) as soon as one
//              overflows, and shrinks when the clusters have stayed far below it for a while.

import { MAX_PASS_LAYERS, layerCapacity } from '../passes/layout.js';

/** The smallest automatic capacity: one compaction pass of 8 layers. */
export const MIN_AUTO_CAPACITY = layerCapacity(MAX_PASS_LAYERS * 4 - 3);
/** Observations in a row that must agree before the capacity shrinks or the tiles double (growing is immediate). */
const PATIENCE = 8;
/** Mean entries per non-empty cluster below which the automatic tiles double (see the top of this file). */
export const SPARSE_BELOW = 3;
/** Mean entries per non-empty cluster, on doubled tiles, above which they go back to the viewport's size. */
export const DENSE_ABOVE = 4.5;

/** Depth slices of an automatic grid while its tiles are at the viewport's size (half that while they are doubled). */
export const AUTO_SLICES = 64;

/** The tile size of an automatic grid for a viewport (see the top of this file). @param {number} w @param {number} h */
export function autoTileSize(w, h) {
  return Math.min(64, Math.max(4, Math.round(Math.sqrt(Math.sqrt(w * h)))));
}

/**
 * @param {{tileSize: number | 'auto', slices?: number | 'auto', capacity: number | 'auto', maxCapacity: number}} o
 *   slices: left out, a fixed AUTO_SLICES
 */
export function createGridController(o) {
  const autoTile = o.tileSize === 'auto', autoCap = o.capacity === 'auto', autoSlices = o.slices === 'auto';
  const firstTile = autoTile ? 8 : /** @type {number} */ (o.tileSize); // a fixed tile size, or base until the first viewport
  let capacity = autoCap ? MIN_AUTO_CAPACITY : /** @type {number} */ (o.capacity);
  let seen = -1, roomy = 0;
  // The viewport's automatic tile, whether the tiles are doubled (sparse lights), sparse
  // observations in a row, and whether the next observation is the first on this viewport (it
  // decides at once, so that a new view does not run PATIENCE observations on the wrong grid).
  // rise: how much doubling raised the mean the last time it bounced back (1 until then), fine:
  // the mean that doubled the tiles.
  // The tile size and the slices follow from these (tileNow, slicesNow): not kept apart.
  let base = firstTile, coarse = false, sparse = 0, fresh = true, rise = 1, fine = 0;
  const tileNow = () => (!autoTile ? firstTile : coarse ? Math.min(64, 2 * base) : base);
  const slicesNow = () => (!autoSlices ? /** @type {number} */ (o.slices ?? AUTO_SLICES) : coarse ? AUTO_SLICES / 2 : AUTO_SLICES);

  return {
    /** Does the controller change the grid between resizes (and so need the record statistics)? */
    adaptive: autoCap || autoTile,
    get tileSize() { return tileNow(); },
    /** Depth slices (clusters per tile of the plain grid). */
    get slices() { return slicesNow(); },
    get capacity() { return capacity; },
    /** The controller's state, for restore(). */
    save() { return { capacity, base, coarse, sparse, roomy, seen, fresh, rise, fine }; },
    /**
     * Go back to a saved state (the grid chosen since could not be laid out).
     * @param {{capacity: number, base: number, coarse: boolean, sparse: number, roomy: number, seen: number, fresh: boolean, rise: number, fine: number}} v
     */
    restore(v) { ({ capacity, base, coarse, sparse, roomy, seen, fresh, rise, fine } = v); },
    /** The tile size for a new viewport size. @param {number} w @param {number} h */
    forViewport(w, h) {
      if (autoTile) base = autoTileSize(w, h);
      seen = -1;
      fresh = true;
      rise = 1;
      return tileNow();
    },
    /**
     * Statistics of a recent frame (or null). Returns true when the tile size or the capacity changed.
     * @param {import('../passes/stats.js').RecordStats | null} s
     */
    observe(s) {
      if (!s || s.frame === seen) return false;
      seen = s.frame;
      let changed = false;
      if (autoTile) {
        const tile0 = tileNow(), slices0 = slicesNow();
        const mean = s.nonEmpty > 0 ? s.pairs / s.nonEmpty : 0;
        const first = fresh;
        fresh = false;
        // a fixed capacity: double only with room for the fuller clusters, back on an overflow
        const room = autoCap || 2 * s.maxPerCluster <= capacity;
        if (!coarse && mean < SPARSE_BELOW && mean * rise <= DENSE_ABOVE && room) {
          if (first || ++sparse >= PATIENCE) { coarse = true; fine = mean; }
        } else {
          sparse = 0;
          if (coarse && (mean > DENSE_ABOVE || (!autoCap && s.overflowed > 0))) {
            coarse = false;
            if (mean > DENSE_ABOVE) rise = Math.max(rise, mean / Math.max(fine, 1)); // (fine 0: no light was in view)
          }
        }
        if (tileNow() !== tile0 || slicesNow() !== slices0) { // (at a 64 px viewport tile only the slices change)
          sparse = 0;
          changed = true;
        }
      }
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
