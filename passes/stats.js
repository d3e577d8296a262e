// Pass stats: this frame's record statistics (largest count, sum, non-empty and overflowing
// clusters) reduced on the GPU (glsl/stats.frag: a fragment per records row, then one), copied
// into a pixel-pack buffer and fenced. No wait, ever: `poll()` (at the start of a later update(),
// when the frames before have left the queue) takes the 16 bytes once the fence has signalled,
// and until then no new statistics are started. The grid controller (src/adaptive.js) lives on
// these: results a few frames old.
// Every STATS_EVERY frames at least, not every frame: taking the 16 bytes (getBufferSubData) is
// a synchronous round trip to the GPU process even after the fence, in Chromium and Firefox alike
// (0.35-0.41 ms on an idle context; 1.05 ms a frame in the benchmark, 256 plaza lights at
// 320x180, where the pre-pass's draw was still queued before it; Firefox 1-2.6 ms a call, most
// at 65,536 lights). The pass times each round trip (smoothCost) and spaces the readbacks so
// that they cost at most READBACK_BUDGET_MS a frame on average, up to STATS_MOST_EVERY frames
// apart (statsInterval; a round trip over 3.2 ms then costs more); otherwise the readback alone
// would make the CPU time of a frame grow with the scene.
// A new layout (a resize, a new capacity) is measured at once, so the controller sees its own
// decision without the wait.

import { buildProgram } from '../gl/program.js';
import { frameLocations } from './frame.js';
import { passShell } from './fullscreen.js';

/**
 * @typedef {{maxPerCluster: number, pairs: number, nonEmpty: number, overflowed: number, frame: number, layout: number, readbackMs: number, every: number}} RecordStats
 *   layout: which layout they were made with (it counts resizes), so that statistics of an old grid are not taken for the new;
 *   readbackMs: the readbacks' round trip, smoothed; every: the frames between readbacks that it gives (statsInterval)
 */

/** Fewest frames from the start of one statistics readback to the next (a new layout starts one at once). */
export const STATS_EVERY = 8;
/** Most frames between two readbacks, however slow the round trip (the grid controller's latency). */
export const STATS_MOST_EVERY = 32;
/** The average CPU time a frame the readbacks may take, in ms. */
export const READBACK_BUDGET_MS = 0.1;

/**
 * Frames between readbacks for a round trip of `costMs`: as few as keep the readbacks' average
 * cost a frame within READBACK_BUDGET_MS, from STATS_EVERY to STATS_MOST_EVERY.
 * @param {number} costMs
 */
export function statsInterval(costMs) {
  if (!(costMs >= 0)) return STATS_EVERY; // (NaN: no clock reading yet)
  return Math.min(STATS_MOST_EVERY, Math.max(STATS_EVERY, Math.ceil(costMs / READBACK_BUDGET_MS - 1e-9)));
}

/**
 * The smoothed round trip after one more of `tookMs` (`costMs` NaN: the first). 3/4 old, 1/4 new:
 * one slow round trip (a busy moment) does not stretch the cadence alone, and a coarse clock
 * (Firefox rounds performance.now() to a millisecond) averages out. The first is taken at most
 * as what STATS_EVERY allows, so that one slow first readback (programs still warming up) does
 * not stretch the next several gaps; a truly slow round trip is reached within a few readbacks.
 * @param {number} costMs @param {number} tookMs
 */
export function smoothCost(costMs, tookMs) {
  return Number.isNaN(costMs) ? Math.min(tookMs, STATS_EVERY * READBACK_BUDGET_MS) : 0.75 * costMs + 0.25 * tookMs;
}

/**
 * @param {WebGL2RenderingContext} gl @param {import('./frame.js').PassContext} ctx
 */
export function createStatsPass(gl, ctx) {
  const { tracker } = ctx;
  /** @param {boolean} rows */
  const build = (rows) => {
    const program = buildProgram(gl, tracker, { pass: 'stats', vert: 'fullscreen.vert', frag: 'stats.frag', sources: ctx.sources, defines: { ...ctx.defines, CL_STATS_ROWS: rows } });
    return { program, locs: frameLocations(gl, program, ['clRecords', 'clStatsRows', 'clStatsSize']) };
  };
  const programs = [build(true), build(false)];
  const shell = passShell(gl, tracker), { targets } = shell;
  const pbo = tracker.buffer();
  gl.bindBuffer(gl.PIXEL_PACK_BUFFER, pbo);
  gl.bufferData(gl.PIXEL_PACK_BUFFER, 16, gl.STREAM_READ);
  gl.bindBuffer(gl.PIXEL_PACK_BUFFER, null);
  /** @type {{sync: WebGLSync, frame: number, layout: number} | null} */ let pending = null;
  /** @type {RecordStats | null} */ let latest = null;
  let w = 0, h = 0, generation = 0;
  let startedFrame = -Infinity, startedGeneration = -1; // the last readback started
  let cost = NaN, every = STATS_EVERY; // the round trip (ms, smoothed) and the cadence it gives
  /** @param {number} frame */
  const idle = (frame) => !!pending || (frame - startedFrame < every && startedGeneration === generation);

  return {
    /** The newest statistics that arrived, or null. */
    get latest() { return latest; },
    /** Which layout is in use (statistics of another say nothing about it). */
    get layout() { return generation; },
    /** Does run() start nothing this frame: a readback is in flight, or the last started under statsInterval() frames ago on this layout? @param {number} frame */
    idle,
    /** @param {import('./layout.js').Layout} layout */
    resize(layout) {
      targets.release();
      w = layout.recordWidth; h = layout.recordHeight;
      targets.add(gl.RGBA32UI, 1, h, [0, 0, 0, 0]);
      targets.add(gl.RGBA32UI, 1, 1, [0, 0, 0, 0]);
      // A readback in flight stays: it is taken as usual and carries the old generation, so it is
      // ignored. (Dropping it would write the pack buffer again before it was read, which Chromium
      // answers with a performance warning and a discarded shadow copy.)
      generation++;
    },
    /**
     * Reduce this frame's records and start their readback (skipped while idle(frame)).
     * @param {import('../glsl/frameUniforms.js').FrameUniforms} u @param {WebGLTexture} records @param {number} frame
     */
    run(u, records, frame) {
      if (idle(frame)) return;
      startedFrame = frame;
      startedGeneration = generation;
      programs.forEach(({ program, locs }, k) => shell.draw(k, program, locs, u, () => {
        gl.activeTexture(gl.TEXTURE0);
        gl.bindTexture(gl.TEXTURE_2D_ARRAY, records);
        gl.uniform1i(locs.clRecords, 0);
        gl.activeTexture(gl.TEXTURE1);
        gl.bindTexture(gl.TEXTURE_2D, k === 1 ? targets.list[0].tex : null);
        gl.uniform1i(locs.clStatsRows, 1);
        gl.uniform2i(locs.clStatsSize, w, h);
      }));
      gl.bindTexture(gl.TEXTURE_2D, null);
      gl.activeTexture(gl.TEXTURE0);
      gl.bindTexture(gl.TEXTURE_2D_ARRAY, null);
      gl.bindBuffer(gl.PIXEL_PACK_BUFFER, pbo);
      // New storage for every readback: Chromium keeps a shadow copy of a fenced READ buffer and
      // warns ("written again before being read back") when the same storage is written again,
      // even after it was read (measured in Chromium 156; re-specifying the 16 bytes is free).
      gl.bufferData(gl.PIXEL_PACK_BUFFER, 16, gl.STREAM_READ);
      gl.readPixels(0, 0, 1, 1, gl.RGBA_INTEGER, gl.UNSIGNED_INT, 0); // into the pack buffer: queued, no wait
      gl.bindBuffer(gl.PIXEL_PACK_BUFFER, null);
      shell.end();
      const sync = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
      gl.flush(); // a fence signals only once the commands before it are on their way
      if (sync) pending = { sync, frame, layout: generation };
    },
    /** Take the statistics in flight if the GPU has made them (asks the fence; never waits). */
    poll() {
      if (!pending) return;
      const r = gl.clientWaitSync(pending.sync, 0, 0);
      if (r !== gl.ALREADY_SIGNALED && r !== gl.CONDITION_SATISFIED) return;
      const out = new Uint32Array(4);
      gl.bindBuffer(gl.PIXEL_PACK_BUFFER, pbo);
      const t0 = performance.now();
      gl.getBufferSubData(gl.PIXEL_PACK_BUFFER, 0, out);
      const took = performance.now() - t0;
      gl.bindBuffer(gl.PIXEL_PACK_BUFFER, null);
      gl.deleteSync(pending.sync);
      cost = smoothCost(cost, took);
      every = statsInterval(cost);
      latest = { maxPerCluster: out[0], pairs: out[1], nonEmpty: out[2], overflowed: out[3], frame: pending.frame, layout: pending.layout, readbackMs: cost, every };
      pending = null;
    },
    dispose() {
      shell.dispose(...programs.map((p) => p.program), pbo);
      if (pending) { gl.deleteSync(pending.sync); pending = null; }
    },
  };
}
