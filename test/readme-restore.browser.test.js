// The README's example (examples/minimal.js, run from the built dist/) survives a context loss:
// its frame loop keeps running while the context is lost (nothing throws, resize(0, 0) included),
// and once the browser gives the context back the module has rebuilt itself, the example has
// rebuilt its own program and plane in onRestored, and the frame equals the one before the loss.
import { expect, test } from 'vitest';

const W = 96, H = 64;
const until = (target, name) => new Promise((r) => target.addEventListener(name, r, { once: true }));
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

test('README example: lose the context, restore it, the next frame equals the frame before', async () => {
  const canvas = document.createElement('canvas');
  canvas.style.cssText = `width:${W}px;height:${H}px;display:block`;
  document.body.appendChild(canvas);
  /** @type {WebGL2RenderingContext} */ let gl = null;
  const getContext = HTMLCanvasElement.prototype.getContext;
  HTMLCanvasElement.prototype.getContext = function (type, attrs) {
    // keep the drawing buffer so the test can read what the example's last frame drew
    const ctx = getContext.call(this, type, { ...attrs, preserveDrawingBuffer: true });
    if (this === canvas) gl = ctx;
    return ctx;
  };
  // Count the example's frames, and catch what its frames throw (a thrown frame ends its loop).
  const raf = window.requestAnimationFrame.bind(window);
  let frames = 0;
  /** @type {unknown[]} */ const thrown = [];
  let stop = false;
  window.requestAnimationFrame = (cb) => raf((t) => {
    if (stop) return;
    frames++;
    try { cb(t); } catch (e) { thrown.push(e); }
  });
  /** Wait for n more frames of the example, or 10 s (a loop that died never gets there: the checks below then say so). */
  const waitFrames = async (n) => {
    const f = frames + n, end = performance.now() + 10_000;
    while (frames < f && performance.now() < end) await sleep(10);
  };
  const read = () => {
    const px = new Uint8Array(W * H * 4);
    gl.readPixels(0, 0, W, H, gl.RGBA, gl.UNSIGNED_BYTE, px);
    return px;
  };
  try {
    await import('../examples/minimal.js');
  } finally {
    HTMLCanvasElement.prototype.getContext = getContext;
  }
  try {
    await waitFrames(3);
    const before = read();
    let lit = 0;
    for (let i = 0; i < before.length; i += 4) if (before[i] + before[i + 1] + before[i + 2] > 0) lit++;
    expect(lit / (W * H), 'a lit plane, not a black frame').toBeGreaterThan(0.1);
    expect(gl.getError()).toBe(gl.NO_ERROR);

    const ext = gl.getExtension('WEBGL_lose_context');
    const lost = until(canvas, 'webglcontextlost');
    ext.loseContext();
    await lost;
    expect(gl.drawingBufferWidth).toBe(0); // what the example's frames now see: resize(0, 0), a 0/0 aspect
    const lostAt = frames;
    await waitFrames(5);
    expect(frames - lostAt, 'the loop keeps running while the context is lost').toBeGreaterThanOrEqual(5);
    expect(thrown).toEqual([]);

    const restored = until(canvas, 'webglcontextrestored');
    ext.restoreContext();
    await restored;
    await waitFrames(3);
    const after = read();
    let differing = 0;
    for (let i = 0; i < after.length; i += 4) if (after[i] !== before[i] || after[i + 1] !== before[i + 1] || after[i + 2] !== before[i + 2]) differing++;
    expect(differing, 'pixels that differ from the frame before the loss').toBe(0);
    expect(thrown).toEqual([]);
    expect(gl.getError()).toBe(gl.NO_ERROR); // no object of the lost context was used
  } finally {
    stop = true;
    await sleep(50);
    window.requestAnimationFrame = raf;
    gl?.getExtension('WEBGL_lose_context')?.loseContext();
  }
});
