// The grid controller (src/adaptive.js): the automatic tile size follows the viewport and the
// light density (mean entries per non-empty cluster in the GPU's record statistics), with
// hysteresis; a fixed tile size never moves.
import { describe, expect, test } from 'vitest';
import { AUTO_SLICES, DENSE_ABOVE, MIN_AUTO_CAPACITY, SPARSE_BELOW, autoTileSize, createGridController } from '../src/adaptive.js';
import { READBACK_BUDGET_MS, STATS_EVERY, STATS_MOST_EVERY, smoothCost, statsInterval } from '../passes/stats.js';

let frame = 0;
/** Statistics with a mean of `mean` entries per non-empty cluster (a fullest cluster of `max`). @param {number} mean */
const stats = (mean, nonEmpty = 1000, max = 4, overflowed = 0) => ({ maxPerCluster: max, pairs: Math.round(mean * nonEmpty), nonEmpty, overflowed, frame: frame++, layout: 0, readbackMs: 0.3, every: STATS_EVERY });

describe('automatic tile size', () => {
  test('doubles at once on a new viewport whose lights are sparse, and stays there inside the gap', () => {
    const g = createGridController({ tileSize: 'auto', capacity: 'auto', maxCapacity: 1000 });
    expect(g.adaptive).toBe(true);
    expect(g.forViewport(320, 180)).toBe(15);
    expect(g.observe(stats(2.2))).toBe(true); // the first observation on this viewport decides
    expect(g.tileSize).toBe(30);
    expect(g.observe(stats((SPARSE_BELOW + DENSE_ABOVE) / 2))).toBe(false); // in the gap: no flapping
    expect(g.observe(stats(DENSE_ABOVE))).toBe(false);
    expect(g.tileSize).toBe(30);
    expect(g.observe(stats(DENSE_ABOVE + 0.1))).toBe(true); // dense: back at once
    expect(g.tileSize).toBe(15);
  });

  test('after the first observation, doubling waits for 8 sparse observations in a row', () => {
    const g = createGridController({ tileSize: 'auto', capacity: 'auto', maxCapacity: 1000 });
    g.forViewport(1280, 720);
    expect(g.observe(stats(8.8))).toBe(false); // dense: the viewport's 31 px
    expect(g.tileSize).toBe(31);
    for (let k = 0; k < 7; k++) expect(g.observe(stats(1))).toBe(false);
    expect(g.observe(stats(SPARSE_BELOW))).toBe(false); // not below: the run starts again
    for (let k = 0; k < 7; k++) expect(g.observe(stats(1))).toBe(false);
    expect(g.observe(stats(1))).toBe(true);
    expect(g.tileSize).toBe(62);
    expect(g.observe(stats(0, 0))).toBe(false); // no light in view: stays doubled
    expect(g.tileSize).toBe(62);
    const e = createGridController({ tileSize: 'auto', capacity: 'auto', maxCapacity: 1000 });
    e.forViewport(1280, 720);
    expect(e.observe(stats(0, 0))).toBe(true); // no light in view counts as sparse
    expect(e.tileSize).toBe(62);
  });

  test('a scene whose mean jumps past the gap on doubled tiles does not flap', () => {
    const g = createGridController({ tileSize: 'auto', capacity: 'auto', maxCapacity: 1000 });
    g.forViewport(320, 180);
    expect(g.observe(stats(2.5))).toBe(true); // doubled at once
    expect(g.observe(stats(6))).toBe(true); // 2.4x the mean on doubled tiles: back at once
    expect(g.tileSize).toBe(15);
    for (let k = 0; k < 20; k++) expect(g.observe(stats(2.5))).toBe(false); // 2.5 x 2.4 > 4.5: no second doubling
    for (let k = 0; k < 7; k++) expect(g.observe(stats(1.8))).toBe(false); // 1.8 x 2.4 <= 4.5: doubles, with patience
    expect(g.observe(stats(1.8))).toBe(true);
    expect(g.tileSize).toBe(30);
    g.forViewport(320, 180); // a new viewport forgets the rise
    expect(g.tileSize).toBe(30);
  });

  test('never past 64 px; the same statistics read twice count once; save and restore give the state back', () => {
    const g = createGridController({ tileSize: 'auto', capacity: 'auto', maxCapacity: 1000 });
    g.forViewport(8192, 8192);
    expect(autoTileSize(8192, 8192)).toBe(64);
    expect(g.observe(stats(1))).toBe(false); // doubled 64 is 64: no change
    expect(g.tileSize).toBe(64);
    const h = createGridController({ tileSize: 'auto', capacity: 'auto', maxCapacity: 1000 });
    h.forViewport(320, 180);
    h.observe(stats(8));
    const s = stats(1);
    h.observe(s);
    for (let k = 0; k < 10; k++) expect(h.observe(s)).toBe(false); // one frame's statistics, seen once
    expect(h.tileSize).toBe(15);
    const saved = h.save();
    for (let k = 0; k < 7; k++) h.observe(stats(1));
    expect(h.tileSize).toBe(30);
    h.restore(saved);
    expect([h.tileSize, h.capacity]).toEqual([15, MIN_AUTO_CAPACITY]);
    expect(h.observe(s)).toBe(false); // the last statistics seen restored too: not counted again
    expect(h.observe(stats(1))).toBe(false); // the sparse run restored too: 2 of 8
    const v = createGridController({ tileSize: 'auto', capacity: 'auto', maxCapacity: 1000 });
    v.forViewport(320, 180);
    v.observe(stats(8));
    const before = v.save();
    v.forViewport(640, 360); // a resize whose layout then fails
    v.restore(before);
    expect(v.observe(stats(1))).toBe(false); // not a first observation again: no immediate doubling
    expect(v.tileSize).toBe(15);
  });

  test('with a fixed capacity the tiles double only with room for fuller clusters, and come back on an overflow', () => {
    const g = createGridController({ tileSize: 'auto', capacity: 12, maxCapacity: 1000 });
    expect(g.adaptive).toBe(true); // the tile size needs the statistics
    g.forViewport(320, 180);
    expect(g.observe(stats(1, 1000, 7))).toBe(false); // 2 x 7 > 12: no room
    for (let k = 0; k < 7; k++) g.observe(stats(1, 1000, 6));
    expect(g.observe(stats(1, 1000, 6))).toBe(true); // 2 x 6 <= 12
    expect([g.tileSize, g.capacity]).toEqual([30, 12]);
    expect(g.observe(stats(2, 1000, 13, 1))).toBe(true); // a cluster over the fixed capacity: back
    expect([g.tileSize, g.capacity]).toEqual([15, 12]);
  });

  test('a fixed tile size never moves; the capacity alone adapts', () => {
    const g = createGridController({ tileSize: 16, capacity: 'auto', maxCapacity: 1000 });
    g.forViewport(320, 180);
    for (let k = 0; k < 20; k++) expect(g.observe(stats(1))).toBe(false);
    expect(g.tileSize).toBe(16);
    const fixed = createGridController({ tileSize: 16, capacity: 64, maxCapacity: 1000 });
    expect(fixed.adaptive).toBe(false);
    expect(createGridController({ tileSize: 'auto', capacity: 64, maxCapacity: 1000 }).adaptive).toBe(true); // the tile size needs the statistics
  });
});

describe('automatic slices', () => {
  test("'auto' slices halve while the automatic tiles are doubled; fixed slices, or fixed tiles, never move them", () => {
    const g = createGridController({ tileSize: 'auto', slices: 'auto', capacity: 'auto', maxCapacity: 1000 });
    g.forViewport(320, 180);
    expect(g.slices).toBe(AUTO_SLICES);
    expect(g.observe(stats(2.2))).toBe(true);
    expect([g.tileSize, g.slices]).toEqual([30, AUTO_SLICES / 2]);
    g.forViewport(1280, 720); // a new viewport keeps the doubling until its statistics say otherwise
    expect([g.tileSize, g.slices]).toEqual([62, AUTO_SLICES / 2]);
    expect(g.observe(stats(DENSE_ABOVE + 1))).toBe(true);
    expect([g.tileSize, g.slices]).toEqual([31, AUTO_SLICES]);
    const saved = g.save();
    for (let k = 0; k < 8; k++) g.observe(stats(1, 1000, 4));
    expect(g.slices).toBe(AUTO_SLICES / 2);
    g.restore(saved);
    expect([g.tileSize, g.slices]).toEqual([31, AUTO_SLICES]);
    // at a 64 px viewport tile the doubling changes the slices alone
    const big = createGridController({ tileSize: 'auto', slices: 'auto', capacity: 'auto', maxCapacity: 1000 });
    big.forViewport(8192, 8192);
    expect(big.observe(stats(1))).toBe(true);
    expect([big.tileSize, big.slices]).toEqual([64, AUTO_SLICES / 2]);
    const fixed = createGridController({ tileSize: 'auto', slices: 20, capacity: 'auto', maxCapacity: 1000 });
    fixed.forViewport(320, 180);
    expect(fixed.observe(stats(2.2))).toBe(true);
    expect([fixed.tileSize, fixed.slices]).toEqual([30, 20]);
    const omitted = createGridController({ tileSize: 'auto', capacity: 'auto', maxCapacity: 1000 }); // slices left out: a fixed 64
    omitted.forViewport(320, 180);
    expect(omitted.observe(stats(2.2))).toBe(true);
    expect([omitted.tileSize, omitted.slices]).toEqual([30, AUTO_SLICES]);
    const tiles = createGridController({ tileSize: 16, slices: 'auto', capacity: 'auto', maxCapacity: 1000 });
    tiles.forViewport(320, 180);
    tiles.observe(stats(1));
    expect([tiles.tileSize, tiles.slices]).toEqual([16, AUTO_SLICES]);
  });
});

describe('the statistics readback cadence (passes/stats.js)', () => {
  test('spaces the readbacks so that their round trips cost at most the budget a frame, within its bounds', () => {
    expect(statsInterval(NaN)).toBe(STATS_EVERY); // no round trip timed yet
    expect(statsInterval(0)).toBe(STATS_EVERY);
    expect(statsInterval(0.4)).toBe(STATS_EVERY); // Chromium on an idle context: every 8th frame, as before
    expect(statsInterval(1)).toBe(10); // Firefox at 256 plaza lights
    expect(statsInterval(2.6)).toBe(26); // Firefox at 65,536
    expect(statsInterval(100)).toBe(STATS_MOST_EVERY); // never slower than this, however slow
    for (const ms of [0.85, 1, 1.7, 2.6, 3.1]) {
      const n = statsInterval(ms);
      expect(ms / n).toBeLessThanOrEqual(READBACK_BUDGET_MS + 1e-12); // within the budget
      expect(ms / (n - 1)).toBeGreaterThan(READBACK_BUDGET_MS); // and no later than it needs
    }
  });

  test('the round trip is smoothed, and a slow first one does not stretch the cadence alone', () => {
    expect(smoothCost(NaN, 0.3)).toBe(0.3);
    expect(smoothCost(NaN, 50)).toBe(STATS_EVERY * READBACK_BUDGET_MS); // capped: the first gap stays 8
    expect(statsInterval(smoothCost(NaN, 50))).toBe(STATS_EVERY);
    expect(smoothCost(1, 3)).toBeCloseTo(1.5, 12); // 3/4 old, 1/4 new
    // a steady 2.6 ms round trip is reached within a few readbacks; one spike moves it a quarter
    let c = NaN;
    for (let k = 0; k < 12; k++) c = smoothCost(c, 2.6);
    expect(c).toBeGreaterThan(2.5);
    expect(statsInterval(c)).toBe(26);
    let q = NaN;
    for (let k = 0; k < 12; k++) q = smoothCost(q, 0.3);
    expect(statsInterval(smoothCost(q, 5))).toBeLessThan(statsInterval(5));
  });
});
