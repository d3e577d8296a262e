// The README's minimal example is examples/minimal.js, verbatim, and it runs against the built
// dist/ package (the alias in vitest.config.js): a plane lit by 1,000 lights, not blank.
import { expect, test } from 'vitest';
import readme from '../README.md?raw';
import example from '../examples/minimal.js?raw';

test('README example is examples/minimal.js and renders a lit plane from dist/', async () => {
  expect(readme).toContain(example.trim());
  const canvas = document.createElement('canvas');
  canvas.style.cssText = 'width:96px;height:64px;display:block';
  document.body.appendChild(canvas);
  let gl = null;
  const original = HTMLCanvasElement.prototype.getContext;
  HTMLCanvasElement.prototype.getContext = function (type, attrs) {
    // keep the drawing buffer so the test can read it after the example's frame
    const ctx = original.call(this, type, { ...attrs, preserveDrawingBuffer: true });
    if (this === canvas) gl = ctx;
    return ctx;
  };
  try {
    await import('../examples/minimal.js');
  } finally {
    HTMLCanvasElement.prototype.getContext = original;
  }
  await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => setTimeout(r, 50))));
  const px = new Uint8Array(96 * 64 * 4);
  gl.readPixels(0, 0, 96, 64, gl.RGBA, gl.UNSIGNED_BYTE, px);
  let lit = 0;
  for (let i = 0; i < px.length; i += 4) if (px[i] + px[i + 1] + px[i + 2] > 0) lit++;
  expect(lit / (96 * 64)).toBeGreaterThan(0.1);
  expect(gl.getError()).toBe(gl.NO_ERROR);
  // Stop the example's frame loop: drop its next requestAnimationFrame, then free the context.
  const raf = window.requestAnimationFrame;
  let stopped = false;
  window.requestAnimationFrame = (cb) => { stopped = true; return 0; };
  await new Promise((r) => setTimeout(r, 200));
  window.requestAnimationFrame = raf;
  expect(stopped).toBe(true);
  gl.getExtension('WEBGL_lose_context').loseContext();
});
