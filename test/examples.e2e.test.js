// Every example in examples/ (each one page and one module importing the package by its name),
// served as `npm run example` serves it (examples/vite.config.js) and opened in Debian's Chromium
// (SwiftShader) through playwright-core: it renders a lit image, logs no error, leaves
// gl.getError() at 0, and survives a context loss (lit again after the restore, no error).
import fs from 'node:fs';
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import { WATCH_GL, devServerAndChromium, frames, lastFrame, watchProblems } from './helpers/pages.js';

const EXAMPLES = fs.readdirSync('examples').filter((f) => f.endsWith('.html') && f !== 'index.html').map((f) => f.slice(0, -5)).sort();
const W = 200, H = 150;
/** @type {Awaited<ReturnType<typeof devServerAndChromium>>} */ let env;

beforeAll(async () => { env = await devServerAndChromium('examples/vite.config.js'); }, 60_000);
afterAll(() => env?.close());

describe('examples', () => {
  test('there are the README\'s five, and the index and the README name each one', () => {
    expect(EXAMPLES).toEqual(['depth-prepass', 'gpu-lights', 'minimal', 'spots', 'transparency']);
    const index = fs.readFileSync('examples/index.html', 'utf8'), readme = fs.readFileSync('README.md', 'utf8');
    for (const name of EXAMPLES) {
      expect(index).toContain(`href="${name}.html"`);
      expect(readme).toContain(`npm run example -- ${name}`);
    }
  });

  test.each(EXAMPLES)('%s renders a lit image with no error, and again after a context loss', async (name) => {
    const page = await env.browser.newPage({ viewport: { width: W, height: H } });
    const problems = watchProblems(page);
    await page.addInitScript(WATCH_GL);
    await page.goto(`${env.base}${name}.html`);
    await page.waitForFunction(() => /** @type {any} */ (window).__gl, null, { timeout: 60_000 });
    await frames(page, 4);
    const first = await lastFrame(page, 12);
    expect(first.size).toEqual([W, H]);
    expect(first.error).toBe(0);
    expect(first.lit, 'lit fraction before the loss').toBeGreaterThan(0.05);
    // lose the context, let the loop run, give it back
    await page.evaluate(() => new Promise((resolve) => {
      const gl = /** @type {any} */ (window).__gl, ext = gl.getExtension('WEBGL_lose_context');
      /** @type {any} */ (window).__lose = ext;
      gl.canvas.addEventListener('webglcontextlost', resolve, { once: true });
      ext.loseContext();
    }));
    await frames(page, 4);
    await page.evaluate(() => new Promise((resolve) => {
      const w = /** @type {any} */ (window);
      w.__gl.canvas.addEventListener('webglcontextrestored', resolve, { once: true });
      w.__lose.restoreContext();
    }));
    await frames(page, 4);
    const after = await lastFrame(page, 12);
    expect(after.error).toBe(0);
    expect(after.lit, 'lit fraction after the restore').toBeGreaterThan(0.05);
    console.log(`${name}: lit ${(100 * first.lit).toFixed(1)} % of ${W}x${H}, after a context loss ${(100 * after.lit).toFixed(1)} %`);
    expect(problems).toEqual([]);
    await page.close();
  }, 120_000);
});
