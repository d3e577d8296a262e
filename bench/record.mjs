// From what the page returned for one case to its record in bench/results/latest.json: frame
// statistics, the image error against the group's physically based reference (computed in the
// page), the culling counts. Also the schema the test checks (validateResults).

/** @param {number[]} a @param {number} q */
export function quantile(a, q) {
  if (!a.length) return null;
  const s = [...a].sort((x, y) => x - y);
  const i = q * (s.length - 1), lo = Math.floor(i), hi = Math.ceil(i);
  return s[lo] + (s[hi] - s[lo]) * (i - lo);
}

/** What a page's timing of a method is made of (bench/pages/loop.js, and the GPU times of its measure step). */
const TIMING = ['ms', 'cpuMs', 'warmupFrames', 'warmupMs', 'gpuMsByPass', 'gpuPassFrames', 'gpuTimerSamples'];

/**
 * A method timed in two pages (bench/plan.mjs retimed): the first page's result (it alone
 * measured lists, counts and image) with the timing of whichever page had the lower median
 * frame, and `timedPages` saying both pages' median frame and CPU ms and which page was kept. A
 * failed second page keeps the first's timing and says why. The pages name the method they
 * timed (bench/pages/group.js): a second page of another method is an error, not a faster page.
 * @param {any} first @param {any} second
 */
export function fasterPage(first, second) {
  if (!second.failed && second.method !== first.method) throw new Error(`fasterPage: the second page timed ${second.method}, the first ${first.method}`);
  const m1 = quantile(first.ms || [], 0.5), m2 = second.failed ? null : quantile(second.ms || [], 0.5);
  const cpu = [quantile(first.cpuMs || [], 0.5), second.failed ? null : quantile(second.cpuMs || [], 0.5)];
  const useSecond = m1 !== null && m2 !== null && m2 < m1;
  /** @type {any} */ const out = { ...first, timedPages: { msMedian: [m1, m2], cpuMsMedian: cpu, kept: useSecond ? 2 : 1, ...(second.failed ? { secondFailed: second.failed } : {}) } };
  if (useSecond) for (const k of TIMING) out[k] = second[k] ?? null;
  if (second.consoleErrors?.length) out.consoleErrors = [...(first.consoleErrors || []), ...second.consoleErrors];
  return out;
}

/**
 * A group's results after its second page: methods[again[j]] merged with the second page's
 * result j (fasterPage); a failed second page fails every retimed row's second page alike.
 * Returns a new array; rows not retimed are passed through.
 * @param {any[]} methods the first page's results, one per case @param {number[]} again the cases timed again, in the second page's order
 * @param {{failed?: string, methods?: any[], consoleErrors?: string[]}} second what the second page returned
 */
export function mergeSecondPage(methods, again, second) {
  const out = [...methods];
  again.forEach((k, j) => {
    const r = second.failed ? { failed: second.failed } : second.methods?.[j] || { failed: 'no result' };
    out[k] = fasterPage(methods[k], { ...r, consoleErrors: second.consoleErrors });
  });
  return out;
}

/** The images of Babylon.js and three.js are comparable to ours (docs/plaza.md); PlayCanvas's are not. */
export const NOT_COMPARABLE = {
  playcanvas: 'not comparable: PlayCanvas falls off as 1 - d/r (its inverse-squared option multiplies by 16) and its diffuse has no 1/pi, so its image is much brighter than the physical reference by construction',
  'playcanvas-isq': 'not comparable: PlayCanvas\'s inverse-squared falloff multiplies by 16 and its diffuse has no 1/pi, so its image differs from the physical reference by construction',
};
const AGAINST = 'physical reference (inverse square, infinite range, every light), same exposure, clamped 0..1';

/**
 * @param {any} c the planned case @param {any} r what the page returned for it (for ours also `grid`, the grid the module
 *   chose, and `capacity`: with the defaults the module picks them itself)
 * @param {{refNote?: string}} g why the group has no reference, if it has none
 */
export function makeRecord(c, r, g) {
  const ok = !r.failed;
  const ms = ok ? r.ms || [] : [], cpu = ok ? r.cpuMs || [] : [];
  /** @type {any} */ let error = null, errorNote = null;
  if (!ok) errorNote = 'case failed';
  else if (NOT_COMPARABLE[/** @type {'playcanvas'} */ (c.method)]) errorNote = NOT_COMPARABLE[/** @type {'playcanvas'} */ (c.method)];
  else if (r.error) error = { ...r.error, against: AGAINST };
  else errorNote = g.refNote || r.measureFailed || 'no reference image';
  const engine = ['babylon', 'playcanvas', 'playcanvas-isq', 'three', 'three-ours'].includes(c.method);
  const cul = ok ? r.culling || null : null;
  return {
    id: c.id, group: c.groupKey, tag: c.tag, scene: c.scene, method: c.method, variant: c.variant || null, shaderVariant: ok ? r.shaderVariant ?? null : null, engine: engine ? ENGINE_VERSIONS[/** @type {'three'} */ (c.method)] : null,
    lights: c.lights, lightsUsed: !ok ? null : engine ? r.lightsUsed ?? null : c.lights,
    width: c.width, height: c.height, eps: c.eps, range: c.eps ? Math.sqrt(1 / c.eps) : 'the scene\'s own ranges (1.5..4 m)',
    grid: c.grid && c.method !== 'brute-force' ? { ...c.grid, tilesX: r.grid?.tilesX ?? null, tilesY: r.grid?.tilesY ?? null, clusters: r.grid?.clusters ?? null, maskFormatUsed: r.maskFormat ?? null,
      tileSizeUsed: r.grid?.tileSize ?? null, slicesUsed: r.grid?.slices ?? null, capacityUsed: r.capacity ?? null } : r.engineConfig || null,
    msMedian: quantile(ms, 0.5), msP90: quantile(ms, 0.9), frames: ms.length, warmupFrames: r.warmupFrames ?? null,
    firstFrameMs: r.firstFrameMs ?? null, setupMs: r.setupMs ?? null,
    cpuMsPerFrame: quantile(cpu, 0.5), cpuMsP90: quantile(cpu, 0.9),
    gpuMsByPass: ok ? r.gpuMsByPass ?? null : null,
    gpuPassFrames: ok ? r.gpuPassFrames ?? null : null, // the timed frames each pass ran in (statistics: every 8th)
    timedPages: ok ? r.timedPages ?? null : null, // timed in two pages, the faster kept (fasterPage)
    error, errorNote,
    culling: cul ? { evaluatedPerFragment: cul.evaluatedPerFragment, walkedPerFragment: cul.walkedPerFragment ?? null, reachingPerFragment: cul.reachingPerFragment, falsePositiveRatio: cul.falsePositiveRatio, falseNegatives: cul.falseNegatives, fragments: cul.fragments, bucketCheck: cul.bucketCheck } : null,
    cullingNote: cul ? (c.method === 'brute-force' ? 'brute force evaluates every light at every fragment' : null) : engine ? 'not measurable from outside the engine (no access to its per-fragment lists)' : 'not measured',
    lodChange: ok ? r.lodChange ?? null : null,
    clusterStats: ok ? r.clusterStats ?? null : null, memoryBytes: ok ? r.memory ?? null : null,
    failed: r.failed || null, glError: r.glError ?? null,
    consoleErrors: [...new Set(r.consoleErrors || [])].slice(0, 5),
  };
}

/** Versions of the other engines (from their package.json at run time; filled by run.mjs). */
export const ENGINE_VERSIONS = { babylon: '', playcanvas: '', 'playcanvas-isq': '', three: '', 'three-ours': '' };

const NUM = (/** @type {any} */ v) => v === null || (typeof v === 'number' && Number.isFinite(v));

/**
 * Check the result file's shape (not its speed). Returns a list of problems, empty when valid.
 * @param {any} r
 */
export function validateResults(r) {
  /** @type {string[]} */ const bad = [];
  const need = (/** @type {boolean} */ ok, /** @type {string} */ what) => { if (!ok) bad.push(what); };
  for (const k of ['browser', 'renderer', 'date', 'commit']) need(r[k] != null && r[k] !== '', `top-level ${k}`);
  need(Array.isArray(r.cases) && r.cases.length > 0, 'cases[]');
  for (const c of r.cases || []) {
    const at = `case ${c.id}`;
    for (const k of ['scene', 'method']) need(typeof c[k] === 'string', `${at}.${k}`);
    for (const k of ['lights', 'width', 'height', 'frames']) need(Number.isInteger(c[k]), `${at}.${k}`);
    need(c.eps === null || typeof c.eps === 'number', `${at}.eps`);
    need('grid' in c, `${at}.grid`);
    for (const k of ['msMedian', 'msP90', 'cpuMsPerFrame']) need(NUM(c[k]), `${at}.${k}`);
    need(c.gpuMsByPass === null || (typeof c.gpuMsByPass === 'object' && Object.values(c.gpuMsByPass).every(NUM)), `${at}.gpuMsByPass`);
    need('error' in c && (c.error === null || (NUM(c.error.maxAbs) && NUM(c.error.psnr) && NUM(c.error.fracPixelsOver1))), `${at}.error`);
    need(c.error !== null || typeof c.errorNote === 'string', `${at}.errorNote (error is null)`);
    const cu = c.culling;
    need('culling' in c && (cu === null || (['mean', 'p99', 'max'].every((k) => NUM(cu.evaluatedPerFragment?.[k])) && NUM(cu.falsePositiveRatio) && NUM(cu.falseNegatives))), `${at}.culling`);
    if (!c.failed) need(c.frames >= 5, `${at}.frames >= 5`);
  }
  return bad;
}
