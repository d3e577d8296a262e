// Per-pass times by synchronising brackets: a profiling mode for browsers without
// EXT_disjoint_timer_query_webgl2 (Firefox and WebKit here), usable in all. Each pass is
// preceded and followed by a full sync, so its time is the wall-clock time the GPU (or the
// software renderer) takes for it alone. The sync is gl.finish() and a 1x1 readPixels from a
// framebuffer of our own: Chromium's finish() does not wait for the GPU process (measured here:
// 0.1 ms around a 100 ms draw), a readPixels does. It stalls the pipeline at every pass and so
// perturbs what it measures: the sum exceeds what a frame costs without it. For profiling only
// (option gpuTimers: 'finish').

/**
 * @param {WebGL2RenderingContext} gl @param {import('../gl/tracker.js').Tracker} tracker
 */
export function createFinishTimers(gl, tracker) {
  const tex = tracker.texture(), fb = tracker.framebuffer();
  gl.bindTexture(gl.TEXTURE_2D, tex);
  gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA8, 1, 1);
  gl.bindTexture(gl.TEXTURE_2D, null);
  gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
  gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, tex, 0);
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  const px = new Uint8Array(4);
  /** Wait until every command issued so far has run. The passes bind no pack buffer. */
  function sync() {
    gl.finish();
    const read = gl.getParameter(gl.READ_FRAMEBUFFER_BINDING);
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, fb);
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, read);
  }
  /** @type {Record<string, number> | null} */ let latest = null;
  /** @type {Record<string, number> | null} */ let current = null;
  let frame = 0;
  return {
    /** Milliseconds per pass of the last frame, or null before the first. */
    get latest() { return latest; },
    /** Always available: every browser can sync. */
    get available() { return true; },
    /** Never skips a frame (it uses no query, so the application's own timer query is no obstacle). */
    get skipped() { return 0; },
    /** Wait for the GPU (the bench's forward timer uses the same bracket). */
    sync,
    begin() { frame++; current = { frame }; },
    /** @param {string} name @param {() => void} fn */
    time(name, fn) {
      if (!current) { fn(); return; }
      sync();
      const t = performance.now();
      fn();
      sync();
      current[name] = performance.now() - t;
    },
    end() {
      if (!current) return;
      current.total = Object.entries(current).reduce((s, [k, v]) => (k === 'frame' ? s : s + v), 0);
      latest = current;
      current = null;
    },
  };
}
