// WebGL context loss and restore: on loss every GL object is gone, so the tracker forgets them
// (deleting would be pointless); on restore everything is rebuilt from the CPU-side state
// (options, light store copy, viewport size), and then the application hears of it through
// onRestored(), since its own programs, buffers and textures died too and only it can rebuild
// them. preventDefault() on the loss event is what tells the browser we want the context back.

/**
 * @param {WebGL2RenderingContext} gl
 * @param {{lost: () => void, restored: () => void}} on
 * @returns {() => void} stop watching
 */
export function watchContext(gl, on) {
  const canvas = /** @type {HTMLCanvasElement | OffscreenCanvas} */ (gl.canvas);
  if (!canvas || typeof canvas.addEventListener !== 'function') return () => {};
  /** @param {Event} e */
  const lost = (e) => { e.preventDefault(); on.lost(); };
  const restored = () => on.restored();
  canvas.addEventListener('webglcontextlost', lost);
  canvas.addEventListener('webglcontextrestored', restored);
  return () => {
    canvas.removeEventListener('webglcontextlost', lost);
    canvas.removeEventListener('webglcontextrestored', restored);
  };
}

/**
 * The application's restore listeners, called in the order they were added once the module has
 * rebuilt itself. One that throws does not keep the others from running; the first error is
 * rethrown after all ran (the browser then reports it as an uncaught error of the event).
 */
export function createRestoreListeners() {
  /** @type {Set<() => void>} */ const listeners = new Set();
  return {
    /** @param {unknown} fn @returns {() => void} remove it again */
    add(fn) {
      if (typeof fn !== 'function') throw new TypeError(`onRestored listener=${fn === null ? 'null' : typeof fn}, must be a function`);
      const f = /** @type {() => void} */ (fn);
      // A Set keeps one entry per function: wrap it, so that adding one function twice calls it twice.
      const entry = () => f();
      listeners.add(entry);
      return () => { listeners.delete(entry); };
    },
    call() {
      /** @type {unknown[]} */ const errors = [];
      for (const f of [...listeners]) {
        try { f(); } catch (e) { errors.push(e); }
      }
      if (errors.length) throw errors[0];
    },
    clear() { listeners.clear(); },
  };
}
