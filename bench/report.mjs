// The numbers a run is quoted by: ratios measured side by side (ours against brute force, the CPU
// culler and each other engine), the cut-off sweep's growth per halving of eps, CPU time against
// light count, false negatives; and the Markdown/console tables that show them.

import { isHead as HEAD, PASS_SPLIT } from './plan.mjs';
/** Ours with the general chunk as well (plan.mjs TUNED). */
const TUNED_CASE = (/** @type {any} */ c) => c.method === 'gpu-clustered' && c.variant?.name === 'general chunk';
const ok = (/** @type {any} */ c) => c && !c.failed && c.msMedian != null;
/** The median of a case's first page (where it was timed beside every method of its group). @param {any} c */
const firstPage = (c) => c.timedPages?.msMedian?.[0] ?? c.msMedian;
/** Was the case timed in two pages that both gave frames (plan.mjs retimed)? @param {any} c */
const twoPages = (c) => c.timedPages?.msMedian?.[1] != null;
/**
 * Case c's time over base's, like with like: the kept medians where both were timed in two pages
 * (each its faster page, which need not be the same page for both), else the first page's, where
 * the rows timed once ran beside the other.
 * @param {any} c @param {any} base
 */
export const timeOver = (c, base) => (twoPages(c) && twoPages(base) ? c.msMedian / base.msMedian : firstPage(c) / firstPage(base));
const f = (/** @type {number | null | undefined} */ v, d = 1) => (v == null || !Number.isFinite(v) ? '-' : v.toFixed(d));
const ms = (/** @type {any} */ v) => (v == null ? '-' : v >= 1000 ? `${(v / 1000).toFixed(2)} s` : `${v.toFixed(0)} ms`);
const epsName = (/** @type {number | null} */ e) => (e ? `1/${Math.round(1 / e)}` : 'scene');

/**
 * One group's row of summarize(): ours (head grid) and, per other method, how many times slower it ran.
 * @typedef {{group: any, tag: any, scene: any, lights: any, eps: any, width: any, height: any, oursMs: any, tunedMs: any,
 *   slowerBy: Record<string, number | null>, slowerThanTunedBy: Record<string, number | null>}} RatioRow
 */

/** @param {any} r the result object */
export function summarize(r) {
  const cases = r.cases;
  const groups = [...new Set(cases.map((/** @type {any} */ c) => c.group))];
  // Cast: tsc does not drop the nulls from the element type on filter(Boolean).
  const ratios = /** @type {RatioRow[]} */ (groups.map((g) => {
    const cs = cases.filter((/** @type {any} */ c) => c.group === g), ours = cs.find(HEAD);
    if (!ok(ours)) return null;
    /** @type {Record<string, number | null>} */ const vs = {};
    for (const c of cs) if (c !== ours && ok(c) && !(c.method === 'gpu-clustered')) vs[c.method] = timeOver(c, ours);
    const tuned = cs.find(TUNED_CASE);
    /** @type {Record<string, number | null>} */ const vsTuned = {};
    if (ok(tuned)) for (const c of cs) if (ok(c) && c.method !== 'gpu-clustered') vsTuned[c.method] = timeOver(c, tuned);
    return { group: g, tag: ours.tag, scene: ours.scene, lights: ours.lights, eps: ours.eps, width: ours.width, height: ours.height, oursMs: ours.msMedian, tunedMs: ok(tuned) ? tuned.msMedian : null, slowerBy: vs, slowerThanTunedBy: vsTuned };
  }).filter(Boolean));
  const at = (/** @type {string} */ scene, /** @type {number} */ n, w = 320) => ratios.find((x) => (x.tag === 'lights' || x.tag === 'tiny') && x.scene === scene && x.lights === n && x.eps === 1 / 16 && x.width === w);
  const key = at('plaza', 4096) || at('plaza', 32, 128);
  const engines = ['babylon', 'playcanvas', 'playcanvas-isq', 'three'].map((e) => {
    const rs = ratios.filter((x) => x.scene === 'plaza' && x.slowerBy[e] != null);
    const fails = cases.filter((/** @type {any} */ c) => c.method === e && c.failed).map((/** @type {any} */ c) => ({ lights: c.lights, width: c.width, why: c.failed }));
    const tuned = rs.filter((x) => x.slowerThanTunedBy[e] != null);
    return {
      engine: r.engines?.[e] || e, method: e, ratios: rs.map((x) => ({ lights: x.lights, width: x.width, height: x.height, ratio: x.slowerBy[e], ratioTuned: x.slowerThanTunedBy[e] ?? null })),
      // issue 12: ours at most 0.8x its time, i.e. it takes at least 1.25x ours
      met: rs.length ? rs.every((x) => /** @type {number} */ (x.slowerBy[e]) >= 1.25) : null, metTuned: tuned.length ? tuned.every((x) => /** @type {number} */ (x.slowerThanTunedBy[e]) >= 1.25) : null, notRun: fails,
    };
  });
  // Cut-off sweep on the head grid: light-cluster pairs and evaluated lights per halving of eps.
  const sweep = cases.filter((/** @type {any} */ c) => HEAD(c) && ok(c) && c.scene === 'plaza' && c.lights === (key?.lights === 32 ? 32 : 1024) && c.width === 320 && c.eps)
    .sort((/** @type {any} */ a, /** @type {any} */ b) => b.eps - a.eps)
    .map((/** @type {any} */ c) => ({ eps: c.eps, range: c.range, msMedian: c.msMedian, maxAbs: c.error?.maxAbs ?? null, psnr: c.error?.psnr ?? null, pairs: c.clusterStats?.lightClusterPairs ?? null, evaluated: c.culling?.evaluatedPerFragment?.mean ?? null, reaching: c.culling?.reachingPerFragment?.mean ?? null }));
  const growth = (/** @type {string} */ k) => {
    const g = [];
    // Per halving of eps, also between points more than one halving apart.
    for (let i = 1; i < sweep.length; i++) if (sweep[i][k] && sweep[i - 1][k]) g.push((sweep[i][k] / sweep[i - 1][k]) ** (1 / Math.log2(sweep[i - 1].eps / sweep[i].eps)));
    return { perHalving: g, geometricMean: g.length ? Math.exp(g.reduce((s, x) => s + Math.log(x), 0) / g.length) : null };
  };
  const cpu = cases.filter((/** @type {any} */ c) => HEAD(c) && ok(c) && c.tag === 'lights' && c.scene === 'plaza').sort((/** @type {any} */ a, /** @type {any} */ b) => a.lights - b.lights)
    .map((/** @type {any} */ c) => ({ lights: c.lights, cpuMsPerFrame: c.cpuMsPerFrame, page: c.timedPages?.kept ?? null }));
  const cpuVals = cpu.map((/** @type {any} */ x) => x.cpuMsPerFrame);
  // Light LOD skips lights on purpose (opt-in): its misses are its error, reported in its rows, not culling misses.
  const withCulling = cases.filter((/** @type {any} */ c) => c.culling && !c.variant?.lodPixels);
  const fn = withCulling.reduce((/** @type {number} */ s, /** @type {any} */ c) => s + c.culling.falseNegatives, 0);
  return {
    ratios,
    three: threeRows(cases),
    skips: skipRows(cases),
    targets: {
      bruteForce20x: key ? { at: `${key.scene}, ${key.lights} lights, ${key.width}x${key.height}`, ratio: key.slowerBy['brute-force'] ?? null, met: key.slowerBy['brute-force'] != null ? key.slowerBy['brute-force'] >= 20 : null } : null,
      fasterThanEngines: engines,
      cpuFlat: { perLights: cpu, maxOverMin: cpuVals.length > 1 ? Math.max(...cpuVals) / Math.min(...cpuVals) : null },
      zeroFalseNegatives: { cases: withCulling.length, falseNegatives: fn, met: withCulling.length ? fn === 0 : null },
      ...issue12Targets(cases),
    },
    epsSweep: { lights: sweep.length ? (key?.lights === 32 ? 32 : 1024) : null, points: sweep, pairs: growth('pairs'), evaluated: growth('evaluated'), reaching: growth('reaching'), predicted: 2 ** 1.5 },
  };
}

/**
 * Issue 12's targets that a run can judge, each on the head case (the defaults with the depth
 * pre-pass): lights evaluated per fragment over lights reaching it (plaza 4,096 <= 1.6; the
 * indoor, street and random box scenes <= 2.0), the culling passes' share of the frame at
 * 1280x720 (<= 20 %, where the GPU timers exist), no overflowing cluster at 16,384 and 65,536
 * plaza lights, frame growth per 4x lights from 4,096 (<= 4x), and 16,384 lights no slower than
 * PlayCanvas.
 * @param {any[]} cases
 */
function issue12Targets(cases) {
  const head = cases.filter((c) => HEAD(c) && ok(c));
  const plaza = (/** @type {number} */ n, w = 320) => head.find((c) => c.scene === 'plaza' && c.lights === n && c.width === w && c.eps === 1 / 16 && c.tag !== 'skip');
  const fp = (/** @type {any} */ c) => c?.culling?.falsePositiveRatio ?? null;
  const p4 = plaza(4096) || head.find((c) => c.scene === 'plaza' && c.culling);
  const others = head.filter((c) => c.culling && c.scene !== 'plaza').map((c) => ({ scene: c.scene, lights: c.lights, ratio: fp(c) }));
  const hd = plaza(4096, 1280);
  // With timer queries: everything but the forward draw (the depth pre-pass and the CPU's part
  // included) over the frame. Without (Firefox, WebKit): the pass split variant's culling passes,
  // each between gl.finish() brackets, over its frame (the brackets' own stalls in neither).
  const split = cases.find((c) => ok(c) && c.method === 'gpu-clustered' && c.variant?.name === PASS_SPLIT && c.scene === 'plaza' && c.lights === 4096 && c.width === 1280);
  const timed = hd?.gpuMsByPass?.forward != null ? hd : split?.gpuMsByPass?.forward != null ? split : null;
  const fwd = timed?.gpuMsByPass?.forward;
  // Each pass's median weighted by the share of frames it ran in (statistics: every 8th frame).
  const ran = (/** @type {string} */ k) => (split?.gpuPassFrames?.[k] != null && split.gpuPassFrames.forward ? Math.min(1, split.gpuPassFrames[k] / split.gpuPassFrames.forward) : 1);
  const passSum = timed === split && split ? Object.entries(split.gpuMsByPass).filter(([k]) => k !== 'forward').reduce((a, [k, v]) => a + (v ?? 0) * ran(k), 0) : null;
  const share = !timed || fwd == null ? null : passSum != null ? passSum / timed.msMedian : (timed.msMedian - fwd) / timed.msMedian;
  const dense = [16384, 65536].map((n) => plaza(n)).filter(Boolean).map((c) => ({ lights: c.lights, overflowed: c.clusterStats?.overflowed ?? null, maxPerCluster: c.clusterStats?.maxPerCluster ?? null }));
  const steps = [4096, 16384, 65536].map((n) => plaza(n)).filter(Boolean);
  const growth = steps.slice(1).map((c, i) => ({ from: steps[i].lights, to: c.lights, frame: c.msMedian / steps[i].msMedian,
    reaching: c.culling && steps[i].culling ? c.culling.reachingPerFragment.mean / steps[i].culling.reachingPerFragment.mean : null }));
  const pc16 = cases.find((c) => c.method === 'playcanvas' && ok(c) && c.scene === 'plaza' && c.lights === 16384 && c.width === 320);
  const o16 = plaza(16384);
  return {
    fpPlaza: p4 ? { lights: p4.lights, ratio: fp(p4), met: fp(p4) != null ? fp(p4) <= 1.6 : null } : null,
    fpOther: { scenes: others, met: others.length ? others.every((x) => x.ratio != null && x.ratio <= 2) : null },
    cullingShareHd: hd ? { frameMs: timed ? timed.msMedian : hd.msMedian, forwardMs: fwd ?? null, share, met: share != null ? share <= 0.2 : null, brackets: timed === split && !!split } : null,
    noOverflowDense: { cases: dense, met: dense.length ? dense.every((x) => x.overflowed === 0) : null },
    growth: { steps: growth, met: growth.length ? growth.every((x) => x.frame <= 4) : null },
    denseVsPlayCanvas: o16 && pc16 ? { oursMs: o16.msMedian, playcanvasMs: pc16.msMedian, playcanvasLights: pc16.lightsUsed, met: o16.msMedian <= pc16.msMedian } : null,
  };
}

/**
 * Issue 14's rows: per plaza light count, three.js + ours (the adapter) beside ours and three.js
 * forward in the same group (frame and CPU ms per frame: the CPU column shows whether the adapter
 * adds per-light work with unchanged lights), and the adapter's two state hand-backs.
 * @param {any[]} cases
 */
function threeRows(cases) {
  const at = (/** @type {any} */ g, /** @type {(c: any) => boolean} */ f) => cases.find((c) => c.group === g && f(c));
  const groups = [...new Set(cases.filter((c) => c.method === 'three-ours').map((c) => c.group))];
  return groups.map((g) => {
    const adapter = at(g, (c) => c.method === 'three-ours' && !c.variant), restore = at(g, (c) => c.method === 'three-ours' && c.variant?.state === 'restore');
    const ours = at(g, HEAD), forward = at(g, (c) => c.method === 'three');
    const row = (/** @type {any} */ c) => (ok(c) ? { ms: c.msMedian, cpuMs: c.cpuMsPerFrame } : c ? { failed: c.failed || c.skip || 'no time' } : null);
    // Ours beside the rows timed once: its first page (where they ran), not its kept one.
    const first = (/** @type {any} */ c) => (ok(c) && c.timedPages ? { ms: firstPage(c), cpuMs: c.timedPages.cpuMsMedian?.[0] ?? c.cpuMsPerFrame } : row(c));
    return { group: g, tag: adapter?.tag, lights: adapter?.lights, width: adapter?.width, height: adapter?.height, adapter: row(adapter), ours: first(ours), threeForward: row(forward), stateRestore: row(restore), maxAbs: adapter?.error?.maxAbs ?? null };
  });
}

/**
 * Issue 7's rows: each "skip" item against the head grid beside it (same group, interleaved):
 * speed-up = baseline ms / item ms, the error against the physical reference with and without it,
 * lights evaluated per fragment with and without it.
 * @param {any[]} cases
 */
function skipRows(cases) {
  return cases.filter((c) => c.tag === 'skip' && c.variant).map((c) => {
    const base = cases.find((b) => b.group === c.group && HEAD(b));
    const both = ok(c) && ok(base);
    return {
      scene: c.scene, lights: c.lights, eps: c.eps, width: c.width, height: c.height, item: c.variant.name, msMedian: c.msMedian, baselineMs: base?.msMedian ?? null,
      speedup: both ? base.msMedian / c.msMedian : null,
      maxAbs: c.error?.maxAbs ?? null, baselineMaxAbs: base?.error?.maxAbs ?? null, fracOver1: c.error?.fracPixelsOver1 ?? null, baselineFracOver1: base?.error?.fracPixelsOver1 ?? null,
      evaluated: c.culling?.evaluatedPerFragment?.mean ?? null, baselineEvaluated: base?.culling?.evaluatedPerFragment?.mean ?? null,
      falseNegatives: c.culling?.falseNegatives ?? null, lodChange: c.lodChange ?? null, failed: c.failed || base?.failed || null,
    };
  });
}

/** A case's name in tables and progress lines. @param {any} c */
export function label(c) {
  if (c.variant) return `${c.method === 'three-ours' ? 'three.js + ours' : 'gpu-clustered'} + ${c.variant.name}`;
  if (c.method === 'gpu-clustered' || c.method === 'cpu-clustered') {
    const g = c.grid;
    // the grid the module used (after its automatic choices) once measured; 'auto' before
    const v = (/** @type {any} */ used, /** @type {any} */ asked) => used ?? asked ?? 'auto';
    return `${c.method} ${g.name} (${v(g.tileSizeUsed, g.tileSize)} px, ${v(g.slicesUsed, g.slices)} sl${g.sliceNear ? ` from ${g.sliceNear} m` : ''}, cap ${v(g.capacityUsed, g.capacity)}, ${v(g.maskFormatUsed, g.maskFormat)})`;
  }
  if (c.method === 'three-ours') return `three.js + ours${c.engine ? ` (three ${c.engine.split(' ')[1]})` : ''}`;
  return c.engine ? `${c.method} (${c.engine.split(' ').pop()})` : c.method;
}

/** @param {any} r */
export function markdown(r) {
  const s = r.summary, t = s.targets, L = [];
  L.push(`Made by \`${r.command}\` on ${r.date.slice(0, 10)} at commit \`${r.commit.slice(0, 12)}\` (library: ${r.library || 'working tree'}), ${r.browser}, renderer **${r.renderer}** (software), ${r.machine}, in ${(r.durationS / 60).toFixed(1)} min.`);
  if (r.summaryRewritten) L.push(`Summary, tables and plots recomputed from these cases by \`${r.summaryRewritten.by}\` on ${r.summaryRewritten.date.slice(0, 10)} at commit \`${r.summaryRewritten.commit.slice(0, 12)}\` (the cases themselves are the run's).`);
  for (const m of r.merged || []) L.push(`Groups ${m.groups.map((/** @type {string} */ g) => `\`${g}\``).join(', ')} re-measured by \`${m.command} --merge\` on ${m.date.slice(0, 10)} at commit \`${m.commit.slice(0, 12)}\` (${m.browser}, ${(m.durationS / 60).toFixed(1)} min).`);
  L.push(`Every number below is a median of timed frames (each ended by a 1-pixel readPixels) at the resolution in its row; the methods of one scene, light count, cut-off and size ran in one page, each in its own WebGL context, interleaved frame by frame (A B C A B C ...). ${r.cases.some((/** @type {any} */ c) => c.timedPages) ? `In the groups that retime (the plaza light sweep and 1280x720 in a full run) the head and the peers were timed again in a second page of their own, and each row keeps its faster page (the case's \`timedPages\` in latest.json has both medians; a ratio between two such rows takes the kept medians, which may come from different pages, a ratio with a row timed once the first page's, beside which it ran). Why: in SwiftShader about one compiled program in four runs slower for its whole life, by chance; in llvmpipe the second page, beside fewer contexts, ran some rows faster than the first (docs/benchmark.md, "Noise between instances"). ` : ''}Software rendering makes absolute times meaningless: read the ratios.`, '');
  L.push('| target | measured | met |', '|---|---|---|');
  if (t.bruteForce20x) L.push(`| ours >= 20x faster than brute force (${t.bruteForce20x.at}) | ${f(t.bruteForce20x.ratio)}x | ${t.bruteForce20x.met ? 'yes' : t.bruteForce20x.met === false ? '**no**' : 'not measured'} |`);
  for (const e of t.fasterThanEngines) {
    const rs = e.ratios.map((/** @type {any} */ x) => `${x.lights}${x.width !== 320 ? ` at ${x.width}x${x.height}` : ''}: ${f(x.ratio, 2)}x${x.ratioTuned != null ? ` (${f(x.ratioTuned, 2)}x)` : ''}`).join(', ');
    const met = (/** @type {boolean | null} */ m) => (m ? 'yes' : m === false ? '**no**' : '-');
    L.push(`| ours at most 0.8x the time of ${e.engine} (its time / ours per light count, >= 1.25 meets it; in brackets / ours with the general chunk, one fixed program) | ${rs || 'not measured'}${e.notRun.length ? `; not run at ${e.notRun.map((/** @type {any} */ x) => x.lights).join(', ')}` : ''} | ${met(e.met)}${e.metTuned != null ? ` (${met(e.metTuned)})` : ''} |`);
  }
  L.push(`| CPU ms per frame flat in light count (ours, unchanged lights) | ${t.cpuFlat.perLights.map((/** @type {any} */ x) => `${x.lights}: ${f(x.cpuMsPerFrame)}${x.page ? ` (page ${x.page})` : ''}`).join(', ')} ms; max/min ${f(t.cpuFlat.maxOverMin, 2)} | ${t.cpuFlat.maxOverMin == null ? '-' : t.cpuFlat.maxOverMin < 2 ? 'yes' : '**no**'} |`);
  L.push(`| zero false negatives | ${t.zeroFalseNegatives.falseNegatives} in ${t.zeroFalseNegatives.cases} cases | ${t.zeroFalseNegatives.met ? 'yes' : '**no**'} |`);
  const yes = (/** @type {boolean | null | undefined} */ m) => (m ? 'yes' : m === false ? '**no**' : 'not measured');
  if (t.fpPlaza) L.push(`| lights evaluated / reaching per fragment <= 1.6 (plaza, ${t.fpPlaza.lights} lights) | ${f(t.fpPlaza.ratio, 2)} | ${yes(t.fpPlaza.met)} |`);
  if (t.fpOther.scenes.length) L.push(`| lights evaluated / reaching <= 2.0 (indoor, street, random boxes) | ${t.fpOther.scenes.map((/** @type {any} */ x) => `${x.scene} ${x.lights}: ${f(x.ratio, 2)}`).join(', ')} | ${yes(t.fpOther.met)} |`);
  if (t.cullingShareHd) L.push(`| culling passes <= 20 % of the frame (plaza, 4096, 1280x720) | ${t.cullingShareHd.share != null ? `${f(100 * t.cullingShareHd.share)} % (frame ${ms(t.cullingShareHd.frameMs)}, forward ${ms(t.cullingShareHd.forwardMs)}${t.cullingShareHd.brackets ? `; no timer queries here: the culling passes of the ${PASS_SPLIT} variant, each between gl.finish() brackets, over its frame` : ''})` : 'no GPU timers in this browser (npm run profile)'} | ${yes(t.cullingShareHd.met)} |`);
  if (t.noOverflowDense.cases.length) L.push(`| no overflowing cluster at 16,384 and 65,536 plaza lights | ${t.noOverflowDense.cases.map((/** @type {any} */ x) => `${x.lights}: ${x.overflowed} (fullest ${x.maxPerCluster})`).join(', ')} | ${yes(t.noOverflowDense.met)} |`);
  if (t.growth.steps.length) L.push(`| frame grows <= 4x per 4x lights from 4,096 (lights reaching a fragment in brackets) | ${t.growth.steps.map((/** @type {any} */ x) => `${x.from} -> ${x.to}: ${f(x.frame, 2)}x (${f(x.reaching, 2)}x)`).join(', ')} | ${yes(t.growth.met)} |`);
  if (t.denseVsPlayCanvas) L.push(`| 16,384 lights no slower than PlayCanvas | ours ${ms(t.denseVsPlayCanvas.oursMs)}, PlayCanvas ${ms(t.denseVsPlayCanvas.playcanvasMs)} (${t.denseVsPlayCanvas.playcanvasLights} lights shaded) | ${yes(t.denseVsPlayCanvas.met)} |`);
  L.push('');
  L.push(...headline(r), '');
  if (s.three?.length) {
    const cell = (/** @type {any} */ x) => (!x ? '-' : x.failed ? String(x.failed).replace(/\|/g, '/').slice(0, 40) : `${ms(x.ms)} (CPU ${f(x.cpuMs, 2)} ms)`);
    L.push('three.js + ours (webgl-clustered-lights/three on three.js\'s WebGLRenderer and MeshStandardMaterial) beside ours and three.js forward in the same page: median frame and, in brackets, CPU ms per frame (update() + render() issued, unchanged lights).', '');
    L.push('| group | lights | size | three.js + ours | ours | three.js forward | three.js + ours, exact restore instead of resetState() |', '|---|---|---|---|---|---|---|');
    for (const t of s.three) L.push(`| ${t.tag} | ${t.lights} | ${t.width}x${t.height} | ${cell(t.adapter)} | ${cell(t.ours)} | ${cell(t.threeForward)} | ${cell(t.stateRestore)} |`);
    L.push('');
  }
  const e = s.epsSweep;
  if (e.points.length) {
    L.push(`Cut-off sweep (plaza, ${e.lights} lights, range = sqrt(1/eps), ours): light-cluster pairs grow ${f(e.pairs.geometricMean, 2)}x per halving of eps (predicted ${f(e.predicted, 2)}x), lights evaluated per fragment ${f(e.evaluated.geometricMean, 2)}x, lights reaching a fragment ${f(e.reaching.geometricMean, 2)}x.`, '');
    L.push('| eps | range m | ms/frame | max abs error | PSNR dB | pairs | evaluated / fragment | reaching / fragment |', '|---|---|---|---|---|---|---|---|');
    for (const p of e.points) L.push(`| ${epsName(p.eps)} | ${f(p.range, 2)} | ${ms(p.msMedian)} | ${f(p.maxAbs, 4)} | ${f(p.psnr)} | ${p.pairs ?? '-'} | ${f(p.evaluated)} | ${f(p.reaching)} |`);
    L.push('');
  }
  if (s.skips?.length) {
    L.push('Skip what a scene doesn\'t need (320x180): each item beside the same configuration without it, in one page, interleaved. Speed-up = frame time without / with (> 1 saves time). Error = max abs against the physical reference, and the share of pixels off by more than 1/255; "same" = identical to without.', '');
    L.push('| scene | lights | eps | item | ms without | ms with | speed-up | max abs err (without -> with) | >1/255 | evaluated / fragment (without -> with) | FN |', '|---|---|---|---|---|---|---|---|---|---|---|');
    for (const k of s.skips) {
      const at = `${k.scene} | ${k.lights} | ${epsName(k.eps)}`;
      if (k.failed) { L.push(`| ${at} | ${k.item} | failed: ${String(k.failed).replace(/\|/g, '/').slice(0, 100)} | | | | | | |`); continue; }
      const same = k.maxAbs === k.baselineMaxAbs && k.fracOver1 === k.baselineFracOver1;
      L.push(`| ${at} | ${k.item} | ${ms(k.baselineMs)} | ${ms(k.msMedian)} | **${f(k.speedup, 2)}x** | ${same ? `same (${f(k.maxAbs, 4)})` : `${f(k.baselineMaxAbs, 4)} -> ${f(k.maxAbs, 4)}`} | ${same ? 'same' : `${f(100 * k.baselineFracOver1, 2)} -> ${f(100 * k.fracOver1, 2)} %`} | ${f(k.baselineEvaluated)} -> ${f(k.evaluated)} | ${k.falseNegatives ?? '-'}${k.lodChange ? ` light-fragment pairs skipped by LOD (by design); against LOD off: max ${f(k.lodChange.maxAbs, 4)}, ${f(100 * k.lodChange.fracPixelsOver1, 2)} % of pixels over 1/255` : ''} |`);
    }
    L.push('');
  }
  L.push('<details><summary>Every case</summary>', '');
  L.push('| scene | lights | eps | size | method | ms median | p90 | frames | CPU ms | GPU ms by pass | max abs err | PSNR | >1/255 | evaluated mean/p99/max | FP ratio | FN |', '|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|');
  for (const c of r.cases) {
    const g = c.gpuMsByPass ? Object.entries(c.gpuMsByPass).filter(([, v]) => v != null).map(([k, v]) => `${k} ${f(/** @type {number} */ (v), /** @type {number} */ (v) < 10 ? 1 : 0)}`).join(', ') : '-';
    const cu = c.culling;
    const row = c.failed ? `${label(c)} | ${c.failed.replace(/\|/g, '/').slice(0, 140)} | | | | | | | | | | |`
      : `${label(c)} | ${ms(c.msMedian)} | ${ms(c.msP90)} | ${c.frames} | ${f(c.cpuMsPerFrame)} | ${g} | ${c.error ? f(c.error.maxAbs, 4) : 'n/a'} | ${c.error ? f(c.error.psnr) : '-'} | ${c.error ? f(100 * c.error.fracPixelsOver1) + ' %' : '-'} | ${cu ? `${f(cu.evaluatedPerFragment.mean)} / ${cu.evaluatedPerFragment.p99} / ${cu.evaluatedPerFragment.max}` : '-'} | ${cu ? f(cu.falsePositiveRatio, 2) : '-'} | ${cu ? cu.falseNegatives : '-'} |`;
    L.push(`| ${c.scene} | ${c.lights}${c.lightsUsed != null && c.lightsUsed !== c.lights ? ` (${c.lightsUsed} used)` : ''} | ${epsName(c.eps)} | ${c.width}x${c.height} | ${row}`);
  }
  L.push('', '</details>', '', 'n/a: no comparable image (see `errorNote` in latest.json). FP ratio = lights evaluated / lights reaching, summed over visible fragments. Engines: ' + Object.values(r.engines).join(', ') + '.');
  return L.join('\n') + '\n';
}

/** @param {any} r */
export function consoleTable(r) {
  const rows = r.cases.map((/** @type {any} */ c) => [c.scene, String(c.lights), epsName(c.eps), `${c.width}x${c.height}`, label(c).slice(0, 60), c.failed ? `FAILED: ${c.failed.slice(0, 50)}` : ms(c.msMedian), String(c.frames), f(c.cpuMsPerFrame), c.error ? f(c.error.maxAbs, 4) : '-', c.culling ? f(c.culling.evaluatedPerFragment.mean) : '-', c.culling ? String(c.culling.falseNegatives) : '-']);
  const head = ['scene', 'lights', 'eps', 'size', 'method', 'median', 'frames', 'cpu ms', 'max err', 'eval/frag', 'FN'];
  const w = head.map((h, i) => Math.max(h.length, ...rows.map((/** @type {string[]} */ x) => x[i].length)));
  const line = (/** @type {string[]} */ x) => x.map((v, i) => v.padEnd(w[i])).join('  ');
  const t = r.summary.targets;
  const lines = [line(head), ...rows.map(line), ''];
  if (t.bruteForce20x) lines.push(`ours vs brute force (${t.bruteForce20x.at}): ${f(t.bruteForce20x.ratio)}x (target 20x: ${t.bruteForce20x.met ? 'met' : 'NOT met'})`);
  for (const e of t.fasterThanEngines) lines.push(`${e.engine} / ours: ${e.ratios.map((/** @type {any} */ x) => `${x.lights}: ${f(x.ratio, 2)}x${x.ratioTuned != null ? ` (tuned ${f(x.ratioTuned, 2)}x)` : ''}`).join(', ') || 'not measured'}`);
  lines.push(`false negatives: ${t.zeroFalseNegatives.falseNegatives} in ${t.zeroFalseNegatives.cases} cases; pairs per halving of eps: ${f(r.summary.epsSweep.pairs.geometricMean, 2)}x (predicted 2.83x)`);
  return lines.join('\n');
}

/**
 * The plaza light sweep at 320x180 as one table: per method and light count, the median frame
 * and how many times our time it is (measured in the same page, interleaved).
 * @param {any} r
 */
function headline(r) {
  const cs = r.cases.filter((/** @type {any} */ c) => c.scene === 'plaza' && c.tag === 'lights' && c.width === 320 && c.eps === 1 / 16);
  const counts = [...new Set(cs.map((/** @type {any} */ c) => c.lights))].sort((a, b) => a - b);
  if (!counts.length) return [];
  const rowName = (/** @type {any} */ c) => (c.variant ? label(c) : c.method === 'gpu-clustered' ? `${c.method} ${c.grid.name}` : c.method);
  const rows = [...new Map(cs.map((/** @type {any} */ c) => [rowName(c), c])).entries()];
  const ours = (/** @type {number} */ n) => cs.find((/** @type {any} */ c) => HEAD(c) && c.lights === n);
  const L = [`Plaza, 320x180, eps 1/16 (range 4 m): median ms per frame, and in brackets that time over ours (gpu-clustered ${cs.find(HEAD)?.grid ? `head: the defaults with the depth pre-pass, here ${cs.find(HEAD).grid.tileSizeUsed ?? cs.find(HEAD).grid.tileSize ?? 'auto'} px tiles, ${cs.find(HEAD).grid.slicesUsed ?? cs.find(HEAD).grid.slices ?? 'auto'} slices` : ''}) measured beside it.`, ''];
  L.push(`| method | ${counts.join(' | ')} |`, `|---|${counts.map(() => '---').join('|')}|`);
  for (const [name, any] of rows) {
    const cells = counts.map((n) => {
      const c = cs.find((/** @type {any} */ x) => x.lights === n && rowName(x) === name);
      if (!c) return '-';
      if (c.failed) return /not run|not supported|link/.test(c.failed) ? (/link/.test(c.failed) ? 'fails to link' : 'not supported') : 'failed';
      const o = ours(n), ratio = o && ok(o) && c !== o ? ` (${f(timeOver(c, o), 2)}x)` : '';
      return `${ms(c.msMedian)}${ratio}${c.lightsUsed != null && c.lightsUsed !== c.lights ? `, ${c.lightsUsed} lights used` : ''}`;
    });
    L.push(`| ${any.engine || name} | ${cells.join(' | ')} |`);
  }
  return L;
}
