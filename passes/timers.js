// Per-pass GPU times from EXT_disjoint_timer_query_webgl2, read without waiting: each frame's
// queries are polled in later frames (QUERY_RESULT_AVAILABLE), a ring of 4 frames deep, and a
// disjoint event (the GPU was interrupted) throws the pending results away. Where the
// extension is missing (Firefox and WebKit here) `latest` stays null and nothing is queried.

const RING = 4;

/**
 * @param {WebGL2RenderingContext} gl @param {import('../gl/tracker.js').Tracker} tracker @param {boolean} enabled
 */
export function createPassTimers(gl, tracker, enabled) {
  const ext = enabled ? gl.getExtension('EXT_disjoint_timer_query_webgl2') : null;
  /** @type {{frame: number, queries: Map<string, WebGLQuery>}[]} */ const pending = [];
  /** @type {WebGLQuery[]} */ const free = [];
  /** @type {Record<string, number> | null} */ let latest = null;
  let frame = 0, skipped = 0;
  /** @type {Map<string, WebGLQuery> | null} */ let current = null;

  function poll() {
    if (!ext) return;
    // Availability is tracked in-process; GPU_DISJOINT is read only once a result is there.
    while (pending.length) {
      const p = pending[0];
      const all = [...p.queries.values()];
      if (!all.every((q) => gl.getQueryParameter(q, gl.QUERY_RESULT_AVAILABLE))) break;
      const disjoint = gl.getParameter(ext.GPU_DISJOINT_EXT);
      pending.shift();
      if (!disjoint) {
        /** @type {Record<string, number>} */ const ms = { frame: p.frame };
        let total = 0;
        for (const [name, q] of p.queries) { ms[name] = gl.getQueryParameter(q, gl.QUERY_RESULT) / 1e6; total += ms[name]; }
        ms.total = total;
        latest = ms;
      }
      free.push(...all);
    }
  }

  return {
    /** GPU milliseconds per pass of the most recent frame whose results arrived, or null. */
    get latest() { return latest; },
    /** Whether the timer extension is in use. */
    get available() { return !!ext; },
    /** Frames left untimed because the application's own TIME_ELAPSED query was active. */
    get skipped() { return skipped; },
    begin() {
      if (!ext) return;
      poll();
      // WebGL allows one TIME_ELAPSED query at a time and none nests: when update() runs inside
      // the application's own, this frame goes untimed rather than break it (the current query
      // is tracked by the browser in-process: no GPU wait).
      if (gl.getQuery(ext.TIME_ELAPSED_EXT, gl.CURRENT_QUERY)) { skipped++; return; }
      frame++;
      // A ring that fills up (results never arriving) drops its oldest frame rather than growing.
      if (pending.length >= RING) free.push(.../** @type {any} */ (pending.shift()).queries.values());
      current = new Map();
    },
    /** @param {string} name @param {() => void} fn */
    time(name, fn) {
      if (!ext || !current) { fn(); return; }
      const q = free.pop() || tracker.query();
      gl.beginQuery(ext.TIME_ELAPSED_EXT, q);
      fn();
      gl.endQuery(ext.TIME_ELAPSED_EXT);
      current.set(name, q);
    },
    end() {
      if (!ext || !current) return;
      if (current.size) pending.push({ frame, queries: current });
      current = null;
    },
  };
}
