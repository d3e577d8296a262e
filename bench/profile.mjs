#!/usr/bin/env node
// `npm run profile -- [options]`: where the time of our frame goes, pass by pass, in any browser.
// One scene / light count / size, one or more library configurations side by side in one page
// (each in its own WebGL context, interleaved frame by frame as in the benchmark), every pass
// and the forward draw bracketed by gl.finish() (the library's gpuTimers: 'finish'), so Firefox
// and WebKit, which have no timer queries, are measured too. The brackets stall the pipeline at
// every pass: the passes' sum exceeds an unperturbed frame; read the split, and compare frame
// times with `npm run bench`.
//
//   --browser chromium|firefox   (default chromium)
//   --scene plaza|street|indoor  --lights N  --size WxH  --eps E (range = sqrt(1/E); default the scene's)
//   --config NAME=JSON           library options of one configuration (repeatable; default: the defaults);
//                                also "general": true (cl.glsl in one fixed program instead of createForwardProgram's
//                                variants, which every configuration uses otherwise), "prepass": true/false (the depth pre-pass),
//                                "order": "spatial" (the scene's lights re-indexed along a Z-order curve, as an application
//                                would: beside "lightOrder": "given" it shows what the module's own spatial order
//                                gives; "scene", the default, keeps the scene's indices), "earlyDepth": true (the
//                                depth drawn into the canvas too, the forward pass on top of it with LEQUAL and no
//                                depth writes: what a renderer with an early depth test saves, bench/probe.mjs)
//   --frames N                   timed frames per configuration (default 12)
//   --counts                     also count lights evaluated / reaching per fragment (slow at high counts)
//   --calls                      also the wall time of every WebGL call in the timed frames (warm-up included),
//                                per frame: a call that waits for the GPU process stalls the main thread,
//                                which no pass timer shows (bench/pages/glCalls.js); use with --cpu
//   --peer NAME                  also a peer in the same page, interleaved (repeatable): babylon, playcanvas,
//                                playcanvas-isq, three, brute-force; its frame and CPU ms only (no pass split)
//   --cpu                        no gl.finish() brackets: frame and CPU ms per frame (update() + draw issued)
//                                as the benchmark measures them, and GPU timer queries where the browser has them
//   --min                        each pass's fastest frame instead of the median (a shared, loaded machine;
//                                not at high light counts: the first timed frame can run before the
//                                automatic capacity has grown, with shorter records and a cheaper compaction)
import { launch } from './browser.mjs';
import { quantile } from './record.mjs';
import { buildPages, serve } from './serve.mjs';

/** Methods --peer may add (bench/plan.mjs's engines and brute force). */
const PEERS = ['babylon', 'playcanvas', 'playcanvas-isq', 'three', 'brute-force'];

/** Light orders a configuration may ask for (bench/pages/scene.js spatialOrder). */
const ORDERS = ['scene', 'spatial'];
/** Configuration keys the bench page takes; the others go to the library (which rejects unknown ones). */
const PAGE_KEYS = ['general', 'prepass', 'order', 'earlyDepth'];

/** @param {string[]} argv */
function parseArgs(argv) {
  const o = { browser: 'chromium', scene: 'plaza', lights: 4096, width: 320, height: 180, eps: /** @type {number | null} */ (1 / 16), frames: 12, counts: false, min: false, cpu: false, calls: false, peers: /** @type {string[]} */ ([]),
    configs: /** @type {{name: string, options: Record<string, any>}[]} */ ([]) };
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i], next = () => argv[++i];
    if (a === '--browser') o.browser = next();
    else if (a === '--scene') o.scene = next();
    else if (a === '--lights') o.lights = Number(next());
    else if (a === '--size') [o.width, o.height] = next().split('x').map(Number);
    else if (a === '--eps') { const e = next(); o.eps = e === 'scene' ? null : Number(eval(e)); } // eslint-disable-line no-eval
    else if (a === '--frames') o.frames = Number(next());
    else if (a === '--counts') o.counts = true;
    else if (a === '--min') o.min = true;
    else if (a === '--cpu') o.cpu = true;
    else if (a === '--calls') o.calls = true;
    else if (a === '--peer') {
      const e = next();
      if (!PEERS.includes(e)) throw new Error(`--peer ${e}: not a peer; one of ${PEERS.join(', ')}`);
      o.peers.push(e);
    }
    else if (a === '--config') {
      const s = next(), k = s.indexOf('=');
      const c = { name: k > 0 ? s.slice(0, k) : s, options: k > 0 ? JSON.parse(s.slice(k + 1)) : {} };
      if (c.options.order !== undefined && !ORDERS.includes(c.options.order)) throw new Error(`--config ${c.name}: order=${JSON.stringify(c.options.order)}, must be one of ${ORDERS.join(', ')}`);
      if (c.options.earlyDepth !== undefined && typeof c.options.earlyDepth !== 'boolean') throw new Error(`--config ${c.name}: earlyDepth=${JSON.stringify(c.options.earlyDepth)}, must be true or false`);
      o.configs.push(c);
    } else throw new Error(`unknown argument ${a} (see the top of bench/profile.mjs)`);
  }
  if (!o.configs.length) o.configs.push({ name: 'defaults', options: {} });
  return o;
}

const fmt = (/** @type {number | null | undefined} */ v) => (v == null ? '-' : v >= 100 ? v.toFixed(0) : v.toFixed(1));
const median = (/** @type {number[]} */ a) => quantile(a, 0.5); // as the benchmark's records (bench/record.mjs)

async function main() {
  const o = parseArgs(process.argv.slice(2));
  const dir = await buildPages({ log: (s) => console.log(`profile: ${s}`) });
  const server = await serve(dir, 'group.html');
  const browser = await launch(/** @type {any} */ (o.browser));
  try {
    const batch = Math.max(64, Math.floor(2 ** 25 / (o.width * o.height)));
    // The library's own defaults unless a configuration says otherwise: the grid fields are left out.
    const methods = o.configs.map((c) => ({
      page: 'ours', scene: o.scene, method: 'gpu-clustered', lights: o.lights, width: o.width, height: o.height, eps: o.eps,
      tileSize: undefined, slices: undefined, sliceNear: undefined, capacity: undefined, maskFormat: 'auto',
      variant: c.options.general ? { name: 'general', general: true } : null, options: Object.fromEntries(Object.entries(c.options).filter(([k]) => !PAGE_KEYS.includes(k))),
      prepass: c.options.prepass, order: c.options.order, earlyDepth: c.options.earlyDepth,
      batch, profile: o.cpu ? false : o.min ? 'min' : true, checkBuckets: false,
    }));
    // Peers in the same page, interleaved with our configurations as in the benchmark (never bracketed).
    for (const e of o.peers) {
      methods.push(/** @type {any} */ ({ page: e === 'brute-force' ? 'ours' : e === 'playcanvas-isq' ? 'playcanvas' : e, scene: o.scene, method: e,
        lights: o.lights, width: o.width, height: o.height, eps: o.eps, variant: null, profile: false, batch, checkBuckets: false }));
      o.configs.push({ name: e, options: {} });
    }
    const group = { reference: null, methods, protocol: { warmup: 3, frames: o.frames, minFrames: 3, budgetMs: 60_000 }, measure: { image: false, counting: o.counts, calls: o.calls } };
    console.log(`profile: ${browser.name} ${browser.version}, ${o.scene}, ${o.lights} lights, ${o.width}x${o.height}, ${o.configs.length} configuration(s), ${o.cpu ? 'no brackets (timer queries where available)' : 'gl.finish() around every pass'}`);
    const r = await browser.runGroup(server.url, group, 1_800_000, (s) => { if (/^setup \d+ failed/.test(s)) console.log(`  ${s}`); });
    if (r.failed) throw new Error(r.failed);
    console.log(`renderer: ${r.info?.renderer}`);
    const passes = [...new Set(r.methods.flatMap((/** @type {any} */ m) => Object.keys(m.gpuMsByPass || {})))];
    const head = ['config', 'frame ms', 'CPU ms', ...passes.map((p) => `${p} ms`), 'grid', 'walked', 'evaluated', 'FP ratio', 'FN'];
    /** @type {string[][]} */ const rows = r.methods.map((/** @type {any} */ m, /** @type {number} */ k) => {
      if (m.failed) return [o.configs[k].name, `FAILED: ${m.failed}`];
      const g = m.grid ? `${m.grid.tilesX}x${m.grid.tilesY}x${m.grid.slices}` : '-';
      const c = m.culling;
      return [o.configs[k].name, fmt(median(m.ms)), fmt(median(m.cpuMs || [])), ...passes.map((p) => fmt(m.gpuMsByPass?.[p])), g,
        c ? fmt(c.walkedPerFragment?.mean) : '-', c ? fmt(c.evaluatedPerFragment.mean) : '-', c ? c.falsePositiveRatio?.toFixed(2) ?? '-' : '-', c ? String(c.falseNegatives) : '-'];
    });
    const width = head.map((h, i) => Math.max(h.length, ...rows.map((row) => String(row[i] ?? '').length)));
    for (const row of [head, ...rows]) console.log(row.map((v, /** @type {number} */ i) => String(v ?? '').padStart(width[i])).join('  '));
    for (const [k, m] of r.methods.entries()) if (m.clusterStats) console.log(`${o.configs[k].name}: clusters ${m.clusterStats.clusters}, non-empty ${m.clusterStats.nonEmpty}, pairs ${m.clusterStats.lightClusterPairs}, max ${m.clusterStats.maxPerCluster}, overflowed ${m.clusterStats.overflowed}`);
    for (const [k, m] of r.methods.entries()) {
      if (!m.glCalls) continue;
      const frames = (m.ms?.length || 0) + (m.warmupFrames || 0);
      const top = Object.entries(/** @type {Record<string, [number, number]>} */ (m.glCalls)).sort((a, b) => b[1][1] - a[1][1]).slice(0, 12);
      const total = Object.values(/** @type {Record<string, [number, number]>} */ (m.glCalls)).reduce((a, [, t]) => a + t, 0);
      console.log(`${o.configs[k].name}: GL calls over ${frames} frames, ${fmt(total / frames)} ms a frame in all; the costliest (calls a frame, ms a frame):`);
      for (const [name, [n, t]] of top) console.log(`  ${name.padEnd(44)} ${(n / frames).toFixed(1).padStart(8)} ${(t / frames).toFixed(2).padStart(9)}`);
    }
    if (r.consoleErrors?.length) console.log(`console errors: ${r.consoleErrors.join(' | ')}`);
  } finally {
    await browser.close();
    await server.close();
    (await import('node:fs')).rmSync(dir, { recursive: true, force: true });
  }
}

if (import.meta.url === `file://${process.argv[1]}`) main().catch((e) => { console.error(e); process.exit(1); });
export { parseArgs };
