// The bench page: window.__runGroup(group) renders the group's physically based reference, sets
// up every method of the group (ours, the CPU culler, brute force, other engines), each in its
// own canvas and fresh WebGL context, times them frame-interleaved (loop.js), then measures each
// (GPU times, lists, culling counts, image error) and returns plain data. Progress goes to the
// console as "[bench] ..." lines, which the runner prints.

import { createBabylon } from './babylon.js';
import { callsOf, installCallTimer, timeCalls } from './glCalls.js';
import { failure, interleave } from './loop.js';
import { createOurs, renderReference } from './ours.js';
import { createPlaycanvas } from './playcanvas.js';
import { createThree } from './three.js';
import { createThreeOurs } from './threeOurs.js';

/** @type {Record<string, (cfg: any) => Promise<any>>} */
const FACTORIES = { ours: createOurs, babylon: createBabylon, playcanvas: createPlaycanvas, three: createThree, 'three-ours': createThreeOurs };

/**
 * @param {{reference: any | null, methods: any[], protocol: {warmup: number, frames: number, minFrames: number, budgetMs: number},
 *          measure: {image: boolean, counting: boolean, calls?: boolean}}} g calls: time every GL call of the timed frames (glCalls.js)
 */
async function runGroup(g) {
  const log = (/** @type {string} */ s) => console.info(`[bench] ${s}`);
  /** @type {Float32Array | null} */ let ref = null;
  /** @type {any} */ let reference = null, info = null;
  if (g.reference) {
    log('reference');
    try {
      const r = await renderReference(g.reference);
      ref = r.image; info = r.info;
      reference = { ms: r.ms };
    } catch (e) { reference = failure(e); }
    log(`reference done ${reference.ms ? `${(reference.ms / 1000).toFixed(1)} s` : reference.failed}`);
  }
  if (g.measure.calls) installCallTimer();
  /** @type {any[]} */ const results = g.methods.map(() => null);
  /** @type {{k: number, m: any}[]} */ const made = [];
  for (const [k, cfg] of g.methods.entries()) {
    log(`setup ${k}`);
    try { made.push({ k, m: await FACTORIES[cfg.page](cfg) }); } catch (e) { results[k] = failure(e); }
    log(`setup ${k} ${results[k]?.failed ? `failed ${results[k].failed}` : 'done'}`);
  }
  timeCalls(!!g.measure.calls);
  const timing = await interleave(made.map((x) => x.m), g.protocol, log);
  timeCalls(false);
  for (const [j, { k, m }] of made.entries()) {
    log(`measure ${k}`);
    /** @type {any} */ let measured = {};
    if (!timing[j].failed) {
      try { measured = await m.measure(ref, { image: g.measure.image, counting: g.measure.counting && g.methods[k].page === 'ours' }); } catch (e) { measured = { measureFailed: failure(e).failed }; }
    }
    try { m.dispose(); } catch { /* a failed engine may not dispose cleanly; its context goes with the page */ }
    results[k] = { method: g.methods[k].method, ...m.facts, ...timing[j], ...measured, ...(g.measure.calls ? { glCalls: callsOf(m.context) } : {}) };
    info ||= m.facts.info;
  }
  return { info, reference, methods: results };
}

/** @type {any} */ (window).__runGroup = async (/** @type {any} */ g) => {
  try { return await runGroup(g); } catch (e) { return failure(e); }
};
/** @type {any} */ (window).__benchReady = true;
