// The timing protocol (docs/benchmark.md, docs/plaza.md), interleaved frame by frame: every
// method of a group has its own canvas and fresh WebGL context in one page, and the timed frames
// go round-robin (A B C A B C ..., the first method rotating every cycle), so a change of load
// on this shared machine hits all methods alike. Each frame is ended by a 1-pixel readPixels.
// A time budget may cut a slow method short, but never below `minFrames` timed frames.

/**
 * @typedef {object} Method one method of a group, ready to render (first frame done)
 * @property {string} name
 * @property {() => void} submit issues one frame's work (CPU side: culling, uploads, draw calls)
 * @property {() => void} finish forces completion (a 1x1 readPixels)
 * @property {() => void} [afterFrame] after each finished frame (timer polling)
 */

/**
 * @param {Method[]} methods
 * @param {{warmup: number, frames: number, minFrames: number, budgetMs: number}} p warmup counts the
 *   first frame (which each method's set-up timed on its own: it includes shader compilation)
 * @param {(s: string) => void} [log]
 */
export async function interleave(methods, p, log) {
  const now = () => performance.now();
  const st = methods.map(() => ({ warm: 1, warmMs: 0, ms: /** @type {number[]} */ ([]), cpuMs: /** @type {number[]} */ ([]), spent: 0, failed: /** @type {string | null} */ (null) }));
  const frame = (/** @type {number} */ i, /** @type {boolean} */ timed) => {
    const m = methods[i], a = now();
    try {
      m.submit();
      const b = now();
      m.finish();
      const c = now();
      m.afterFrame?.();
      if (timed) { st[i].ms.push(c - a); st[i].cpuMs.push(b - a); st[i].spent += c - a; } else { st[i].warm++; st[i].warmMs += c - a; }
    } catch (e) { st[i].failed = failure(e).failed; } // this method stops; the others go on
  };
  const order = (/** @type {number} */ cycle) => methods.map((_, k) => (k + cycle) % methods.length);
  for (let cycle = 0; ; cycle++) {
    const todo = order(cycle).filter((i) => !st[i].failed && st[i].warm < p.warmup && st[i].warmMs < p.budgetMs / 3);
    if (!todo.length) break;
    for (const i of todo) { frame(i, false); await idle(); }
  }
  log?.('timing');
  for (let cycle = 0; ; cycle++) {
    const todo = order(cycle).filter((i) => !st[i].failed && st[i].ms.length < p.frames && (st[i].ms.length < p.minFrames || st[i].spent < p.budgetMs));
    if (!todo.length) break;
    for (const i of todo) { frame(i, true); await idle(); }
  }
  return st.map((s) => ({ warmupFrames: s.warm, warmupMs: s.warmMs, ms: s.ms, cpuMs: s.cpuMs, ...(s.failed ? { failed: s.failed } : {}) }));
}

/** Let the page breathe between frames (timers, GC) without rAF throttling in headless pages. */
function idle() { return new Promise((r) => setTimeout(r, 0)); }

/** @param {WebGL2RenderingContext} gl */
export function readOnePixel(gl) {
  const px = new Uint8Array(4);
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
  return px;
}

/** Renderer strings of a context (unmasked where the browser exposes them). @param {WebGL2RenderingContext} gl */
export function rendererInfo(gl) {
  const dbg = gl.getExtension('WEBGL_debug_renderer_info');
  return {
    renderer: dbg ? gl.getParameter(dbg.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER),
    vendor: dbg ? gl.getParameter(dbg.UNMASKED_VENDOR_WEBGL) : gl.getParameter(gl.VENDOR),
    version: gl.getParameter(gl.VERSION), userAgent: navigator.userAgent,
  };
}

/**
 * A canvas of exactly width x height drawing-buffer pixels (devicePixelRatio 1 in the runner).
 * @param {number} width @param {number} height
 */
export function makeCanvas(width, height) {
  const canvas = document.createElement('canvas');
  canvas.width = width; canvas.height = height;
  canvas.style.width = `${width}px`; canvas.style.height = `${height}px`;
  document.body.appendChild(canvas);
  return canvas;
}

/** Errors become data: a failed method is a result that says why. @param {unknown} e */
export function failure(e) {
  const err = /** @type {Error} */ (e);
  return { failed: `${err.name || 'Error'}: ${String(err.message || e).trim().split('\n')[0]}` };
}
