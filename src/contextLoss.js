// WebGL context loss and restore: on loss every GL object is gone, so the tracker forgets them
// (deleting would be pointless); on restore everything is rebuilt from the CPU-side state
// (options, light store copy, viewport size). preventDefault() on the loss event is what tells
// the browser we want the context back.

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
