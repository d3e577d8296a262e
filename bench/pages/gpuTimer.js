// A TIME_ELAPSED query around one pass per frame (the forward draw, which the library cannot
// time because it does not issue it). Results are polled in later frames, never waited for;
// where EXT_disjoint_timer_query_webgl2 is missing (Firefox, WebKit here) nothing is measured.

/** @param {WebGL2RenderingContext} gl */
export function createGpuTimer(gl) {
  const ext = gl.getExtension('EXT_disjoint_timer_query_webgl2');
  /** @type {WebGLQuery[]} */ const pending = [];
  /** @type {WebGLQuery[]} */ const free = [];
  /** @type {number[]} */ const samples = [];
  return {
    available: !!ext,
    samples,
    /** @param {() => void} fn */
    time(fn) {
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
