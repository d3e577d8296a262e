// A TIME_ELAPSED query around one pass per frame (the forward draw, which the library cannot
// time because it does not issue it). Results are polled in later frames, never waited for;
// where EXT_disjoint_timer_query_webgl2 is missing (Firefox, WebKit here) nothing is measured.
// With `finish` (the profiling mode, bench/profile.mjs) the draw is bracketed by full syncs
// (gl.finish() and a 1-pixel readPixels: Chromium's finish() alone does not wait) and timed on
// the clock instead, in every browser, as the library's gpuTimers: 'finish' does.

/** @param {WebGL2RenderingContext} gl @param {boolean} [finish] */
export function createGpuTimer(gl, finish = false) {
  const ext = finish ? null : gl.getExtension('EXT_disjoint_timer_query_webgl2');
  /** @type {WebGLQuery[]} */ const pending = [];
  /** @type {WebGLQuery[]} */ const free = [];
  /** @type {number[]} */ const samples = [];
  const px = new Uint8Array(4);
  // Reads the bound framebuffer: the forward draw's, complete and RGBA8 in the bench.
  const sync = () => { gl.finish(); gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px); };
  return {
    available: !!ext || finish,
    samples,
    /** @param {() => void} fn */
    time(fn) {
      if (finish) {
        sync();
        const t = performance.now();
        fn();
        sync();
        samples.push(performance.now() - t);
        return;
      }
      if (!ext) { fn(); return; }
      const q = free.pop() || /** @type {WebGLQuery} */ (gl.createQuery());
      gl.beginQuery(ext.TIME_ELAPSED_EXT, q);
      fn();
      gl.endQuery(ext.TIME_ELAPSED_EXT);
      pending.push(q);
    },
    /** Collect finished results (in order); a disjoint event drops what is pending. */
    poll() {
      if (!ext) return;
      if (gl.getParameter(ext.GPU_DISJOINT_EXT)) { free.push(...pending.splice(0)); return; }
      while (pending.length && gl.getQueryParameter(pending[0], gl.QUERY_RESULT_AVAILABLE)) {
        const q = /** @type {WebGLQuery} */ (pending.shift());
        samples.push(gl.getQueryParameter(q, gl.QUERY_RESULT) / 1e6);
        free.push(q);
      }
    },
    dispose() { for (const q of [...pending, ...free]) gl.deleteQuery(q); },
  };
}

/** Median of a list (null when empty). @param {number[]} a */
export function median(a) {
  if (!a.length) return null;
  const s = [...a].sort((x, y) => x - y), m = s.length >> 1;
  return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
}
