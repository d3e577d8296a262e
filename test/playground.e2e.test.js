// The playground, end to end: the Vite dev server (playground/vite.config.js) started in-process
// on a free port, Debian's Chromium (SwiftShader) driven by playwright-core. Pages run in the
// deterministic mode (?frames=N: fixed 1/60 s clock, seeded lights) at a small viewport, and
// are read back through the page's test hook (window.__playground), which draws a frame and
// reads the drawing buffer in the same task. Every GL path ends with gl.getError() === 0.
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import { devServerAndChromium } from './helpers/pages.js';

const W = 320, H = 200;
/** @type {Awaited<ReturnType<typeof devServerAndChromium>>} */ let env;
/** @type {string[]} */ const problems = []; // console errors and uncaught page errors, from every page

/** @param {string} query @param {{init?: string, viewport?: {width: number, height: number}}} [o] */
async function open(query, o = {}) {
  const page = await env.browser.newPage({ viewport: o.viewport ?? { width: W, height: H } });
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`${query}: console.error ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`${query}: page error ${e.message}`));
  if (o.init) await page.addInitScript(o.init);
  await page.goto(`${env.base}${query}`);
  await page.waitForFunction(() => /** @type {any} */ (window).__playground?.ready || /** @type {any} */ (window).__playground?.error, null, { timeout: 90_000 });
  return page;
}

/** Draw the current frame in the page and read it back. @param {import('playwright-core').Page} page */
async function capture(page) {
  const c = await page.evaluate(() => /** @type {any} */ (window).__playground.capture());
  return { width: c.width, height: c.height, px: new Uint8Array(Buffer.from(c.data, 'base64')) };
}

/** @param {{px: Uint8Array}} img */
function pixelStats(img) {
  const n = img.px.length / 4;
  let sum = 0, lit = 0, coloured = 0;
  const colours = new Set();
  for (let p = 0; p < n; p++) {
    const r = img.px[4 * p], g = img.px[4 * p + 1], b = img.px[4 * p + 2];
    const y = 0.3 * r + 0.59 * g + 0.11 * b;
    sum += y;
    if (y > 24) lit++;
    if (Math.max(r, g, b) - Math.min(r, g, b) > 40) coloured++;
    colours.add((r >> 3) << 10 | (g >> 3) << 5 | (b >> 3));
  }
  return { mean: sum / n, litFraction: lit / n, colouredFraction: coloured / n, distinct: colours.size };
}

/** @param {{px: Uint8Array}} a @param {{px: Uint8Array}} b */
function differing(a, b) {
  let n = 0, max = 0;
  for (let p = 0; p < a.px.length; p += 4) {
    const d = Math.max(Math.abs(a.px[p] - b.px[p]), Math.abs(a.px[p + 1] - b.px[p + 1]), Math.abs(a.px[p + 2] - b.px[p + 2]));
    if (d) n++;
    if (d > max) max = d;
  }
  return { pixels: n, max };
}

/** @param {import('playwright-core').Page} page */
const glError = (page) => page.evaluate(() => /** @type {any} */ (window).__playground.getError());
/** @param {import('playwright-core').Page} page @param {Record<string, any>} s */
const set = (page, s) => page.evaluate((v) => /** @type {any} */ (window).__playground.set(v), s);

beforeAll(async () => { env = await devServerAndChromium('playground/vite.config.js'); }, 60_000);
afterAll(() => env?.close());

describe('playground', () => {
  test('the default scene loads with no console errors and shows lit, coloured geometry', async () => {
    const page = await open('?frames=1&res=1');
    expect(await page.evaluate(() => /** @type {any} */ (window).__playground.error)).toBeNull();
    const img = await capture(page);
    expect([img.width, img.height]).toEqual([W, H]);
    const s = pixelStats(img);
    expect(s.litFraction).toBeGreaterThan(0.3); // ground and buildings lit, not a blank or black canvas
    expect(s.colouredFraction).toBeGreaterThan(0.1); // coloured lights, not a grey image
    expect(s.distinct).toBeGreaterThan(300);
    const st = await page.evaluate(() => /** @type {any} */ (window).__playground.state);
    expect([st.scene, st.lights, st.mode, st.view]).toEqual(['plaza', 2048, 'gpu', 'lit']);
    expect([st.tile, st.slices, st.capacity]).toEqual([0, 0, 0]); // the library's defaults: automatic tile size, slices and capacity
    // the stats panel fills in from the asynchronous readback
    await page.waitForFunction(() => /lights per cluster: mean [\d.]+/.test(document.getElementById('stats')?.textContent || ''), null, { timeout: 30_000 });
    expect(await page.locator('#stats').textContent()).toMatch(/GPU memory: .* = [\d.]+ MB/);
    expect(await glError(page)).toBe(0);
    await page.close();
  }, 120_000);

  test('changing a control changes the image and the URL', async () => {
    const page = await open('?frames=1&res=1&lights=256');
    const before = await capture(page);
    await page.evaluate(() => /** @type {any} */ (window).__playground.gui.gui.open());
    // through the real panel: the exposure field of the View folder
    const exposure = page.locator('[data-key="exposure"] input').first();
    await exposure.fill('4');
    await exposure.press('Enter');
    await page.waitForFunction(() => /** @type {any} */ (window).__playground.state.exposure === 4);
    const brighter = await capture(page);
    expect(differing(before, brighter).pixels).toBeGreaterThan(W * H * 0.2);
    expect(pixelStats(brighter).mean).toBeGreaterThan(pixelStats(before).mean);
    // a select of the panel: the debug view
    await page.locator('[data-key="view"] select').selectOption({ label: 'lights per cluster (heat map)' });
    await page.waitForFunction(() => /** @type {any} */ (window).__playground.state.view === 'heat');
    expect(differing(brighter, await capture(page)).pixels).toBeGreaterThan(W * H * 0.2);
    await page.waitForFunction(() => location.search.includes('exposure=4') && location.search.includes('view=heat'), null, { timeout: 5_000 });
    // the camera: a mouse drag orbits, the wheel zooms, W moves (all written to the state)
    /** @returns {Promise<any>} */
    const cam = () => page.evaluate(() => { const s = /** @type {any} */ (window).__playground.state; return { yaw: s.yaw, dist: s.dist, target: s.target }; });
    const c0 = await cam();
    await page.mouse.move(40, 100); await page.mouse.down(); await page.mouse.move(80, 110, { steps: 4 }); await page.mouse.up();
    await page.mouse.move(20, 150); // over the canvas, clear of the panel
    await page.mouse.wheel(0, -200);
    await page.keyboard.down('KeyW'); await page.waitForTimeout(300); await page.keyboard.up('KeyW');
    const c1 = await cam();
    expect(c1.yaw).toBeGreaterThan(c0.yaw);
    expect(c1.dist).toBeLessThan(c0.dist);
    expect(c1.target).not.toEqual(c0.target);
    // and a light control through the hook
    await set(page, { view: 'lit', radius: 2 });
    expect(differing(brighter, await capture(page)).pixels).toBeGreaterThan(W * H * 0.2);
    expect(await glError(page)).toBe(0);
    await page.close();
  }, 120_000);

  test('a URL with state restores that state, and its own URL reproduces the image', async () => {
    const q = '?frames=1&res=1&scene=glass&lights=300&seed=7&spots=0.5&tile=16&slices=12&capacity=40&mask=rgba8&view=heat&heatMax=20' +
      '&exposure=2&grid=1&cam=fly&target=1,2,3&dist=10&yaw=0.3&pitch=-0.2&fov=70&markers=0';
    const page = await open(q);
    const st = await page.evaluate(() => /** @type {any} */ (window).__playground.state);
    expect(st).toMatchObject({ scene: 'glass', lights: 300, seed: 7, spots: 0.5, tile: 16, slices: 12, capacity: 40, mask: 'rgba8', view: 'heat',
      heatMax: 20, exposure: 2, grid: true, cam: 'fly', target: [1, 2, 3], dist: 10, yaw: 0.3, pitch: -0.2, fov: 70, markers: false });
    const facts = await page.evaluate(() => { const p = /** @type {any} */ (window).__playground; return { ...p.stats, gui: Object.fromEntries(['scene', 'lights', 'tile', 'view', 'mask'].map((k) => [k, p.gui.byKey[k].getValue()])) }; });
    expect(facts.maskFormat).toBe('rgba8');
    expect(facts.gui).toEqual({ scene: 'glass', lights: 300, tile: 16, view: 'heat', mask: 'rgba8' });
    const img = await capture(page);
    const url = await page.evaluate(() => /** @type {any} */ (window).__playground.url);
    expect(url).toContain('tile=16');
    await page.close();
    const again = await open(url);
    expect(differing(img, await capture(again))).toEqual({ pixels: 0, max: 0 });
    expect(await glError(again)).toBe(0);
    await again.close();
  }, 120_000);

  test('GPU clustered, CPU-culled clustered and brute force give the same image', async () => {
    // plaza (points); the stress scene with spots and a record capacity of 8 (overflowing clusters);
    // glass (blended transparent panes)
    const scenes = ['?frames=1&res=1&lights=384', '?frames=1&res=1&scene=stress&lights=300&spots=0.3&capacity=8',
      '?frames=1&res=1&scene=glass&lights=200'];
    for (const q of scenes) {
      const page = await open(q);
      const gpu = await capture(page);
      await set(page, { mode: 'cpu' });
      const cpu = await capture(page);
      await set(page, { mode: 'brute' });
      const brute = await capture(page);
      expect(differing(gpu, cpu)).toEqual({ pixels: 0, max: 0 });
      expect(differing(gpu, brute)).toEqual({ pixels: 0, max: 0 });
      expect(pixelStats(gpu).litFraction, q).toBeGreaterThan(0.03); // not blank (the stress scene is mostly dark)
      console.log(`${q}: GPU/CPU ${differing(gpu, cpu).pixels}, GPU/brute ${differing(gpu, brute).pixels} differing pixels of ${W * H}`);
      if (q === scenes[0]) {
        // the difference view counts the same on the page (asynchronous readback)
        await set(page, { mode: 'gpu', view: 'diff' });
        await capture(page);
        await page.waitForFunction(() => /** @type {any} */ (window).__playground.stats.diff?.current, null, { timeout: 30_000 });
        const d = await page.evaluate(() => /** @type {any} */ (window).__playground.stats.diff);
        expect(d).toEqual({ differing: 0, pixels: W * H, maxDiff: 0, current: true });
      }
      if (q.includes('capacity=8')) {
        const c = await page.evaluate(() => /** @type {any} */ (window).__playground.readClusters());
        expect(c.overflowed).toBeGreaterThan(0); // the overflow path was exercised
      }
      expect(await glError(page)).toBe(0);
      await page.close();
    }
  }, 170_000);

  test('every debug view and overlay renders', async () => {
    // 16 slices (the default is 64): clusters that hold more lights, so that some overflow capacity 16
    const page = await open('?frames=1&res=1&scene=indoor&lights=400&slices=16&capacity=16');
    const lit = await capture(page);
    /** @type {Record<string, any>[]} */
    const views = [{ view: 'heat' }, { view: 'slices' }, { view: 'overflow' }, { view: 'reach', reach: 'ratio' }, { view: 'reach', reach: 'evaluated' },
      { view: 'reach', reach: 'reach' }, { view: 'lit', grid: true }, { view: 'lit', grid: false, volumes: true }];
    /** @type {Record<string, number>} */ const changed = {};
    for (const v of views) {
      await set(page, v);
      const img = await capture(page);
      const name = Object.values(v).join('/');
      changed[name] = differing(lit, img).pixels / (W * H);
      expect(pixelStats(img).distinct, name).toBeGreaterThan(20);
      expect(await glError(page), name).toBe(0);
      if (v.view !== 'lit') expect(await page.locator('#legend').isVisible(), name).toBe(true);
    }
    for (const [name, f] of Object.entries(changed)) expect(f, name).toBeGreaterThan(name.startsWith('lit') ? 0.01 : 0.05); // overlays cover less
    console.log('debug views: fraction of pixels changed from the lit image', JSON.stringify(changed));
    await page.close();
  }, 120_000);

  test('GPU-resident lights: the same scene with no per-light CPU work', async () => {
    const page = await open('?frames=1&res=1&lights=512');
    const cpuLights = await capture(page);
    await set(page, { gpuLights: false, radius: 1.01 }); // rebuilt lights: the next frame writes every light
    await capture(page);
    expect((await page.evaluate(() => /** @type {any} */ (window).__playground.stats)).lightWrites).toBe(512);
    await set(page, { radius: 1, gpuLights: true });
    const gpuLights = await capture(page);
    const st = await page.evaluate(() => /** @type {any} */ (window).__playground.stats);
    expect(st.lightWrites).toBe(0);
    expect(await page.locator('#stats').textContent()).toContain('per-light work none (lights move on the GPU)');
    // float32 motion on the GPU against float64 on the CPU: positions agree to ~1e-6 m
    const d = differing(cpuLights, gpuLights);
    expect(d.pixels / (W * H)).toBeLessThan(0.01);
    console.log(`GPU lights against CPU lights: ${d.pixels} of ${W * H} pixels differ, max ${d.max}/255`);
    // CPU culling needs CPU lights: choosing it turns GPU motion off and says so
    const notices = await set(page, { mode: 'cpu' });
    expect(notices.join(' ')).toMatch(/GPU light motion is now off/);
    expect((await page.evaluate(() => /** @type {any} */ (window).__playground.state)).gpuLights).toBe(false);
    expect(await glError(page)).toBe(0);
    await page.close();
  }, 120_000);

  test('errors in plain words: no WebGL2, and wrong URL values', async () => {
    const init = `HTMLCanvasElement.prototype.getContext = function () { return null; };`;
    const page = await open('?frames=1&lights=many&lights2=3', { init });
    expect(await page.locator('#error').isVisible()).toBe(true);
    expect(await page.locator('#error').textContent()).toMatch(/no WebGL2/);
    // a wrong value is reported and replaced by its default; an unknown key is named
    const notices = (await page.evaluate(() => /** @type {any} */ (window).__playground.notices)).join('\n');
    expect(notices).toMatch(/lights="many" must be a whole number from 1 to 65536; using 2048/);
    expect(notices).toMatch(/"lights2" is not a playground setting/);
    expect(await page.locator('#notice').isVisible()).toBe(true);
    await page.close();
  }, 60_000);

  test('every notice and the context-lost screen are readable: on top of the controls panel, none dropped', async () => {
    // A wide window opens the panel at the right, full height: the notices used to sit under it, and only 4 were kept.
    const bad = '&lights=many&tile=9999&slices=lots&mask=r32&fov=500&exposure=-1&nonsense=1';
    const page = await open(`?frames=1&res=1${bad}`, { viewport: { width: 900, height: 560 } });
    const notices = await page.evaluate(() => /** @type {any} */ (window).__playground.notices);
    expect(notices.length).toBe(7);
    expect(await page.locator('.lil-gui.lil-root').evaluate((el) => !el.classList.contains('lil-closed') && el.getBoundingClientRect().height > 300)).toBe(true);
    /** Is every box of `selector` visible, inside the window, and the topmost element at its centre? @param {string} selector */
    const readable = (selector) => page.evaluate((sel) => [...document.querySelectorAll(sel)].map((el) => {
      const r = el.getBoundingClientRect(), x = r.left + r.width / 2, y = r.top + r.height / 2;
      const top = document.elementFromPoint(x, y);
      return { text: (el.textContent || '').slice(0, 40), inside: r.width > 0 && r.left >= 0 && r.top >= 0 && r.right <= innerWidth && r.bottom <= innerHeight, topmost: !!top && el.contains(top) };
    }), selector);
    const lines = await readable('#notice > div');
    expect(lines.map((l) => l.text)).toEqual(notices.map((n) => n.slice(0, 40)));
    expect(lines.filter((l) => !l.inside || !l.topmost)).toEqual([]);
    // the context-lost screen covers everything, the panel included
    await page.evaluate(() => /** @type {HTMLCanvasElement} */ (document.getElementById('view')).getContext('webgl2')?.getExtension('WEBGL_lose_context')?.loseContext());
    await page.waitForFunction(() => /The WebGL context was lost/.test(document.getElementById('error')?.textContent || ''), null, { timeout: 10_000 });
    const screen = await readable('#error h2, #error p');
    expect(screen.length).toBeGreaterThanOrEqual(2);
    expect(screen.filter((l) => !l.inside || !l.topmost)).toEqual([]);
    await page.close();
  }, 60_000);

  test('no page logged a console error', () => {
    expect(problems).toEqual([]);
  });
});
