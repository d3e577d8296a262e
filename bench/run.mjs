#!/usr/bin/env node
// `npm run bench` [-- --quick | --tiny] [--browser chromium|firefox] [--out DIR] [--lib REV] [--only TAG] [--merge]
// Builds the bench pages, drives one headless browser through the plan (plan.mjs): per group the
// physically based reference first, then its methods interleaved frame by frame, a fresh browser
// context per group; in the groups that retime, the head and the peers timed again in a second
// page, each keeping its faster page (plan.mjs retimed). Prints progress, then a table; writes latest.json, latest.md and two SVG plots.
import { execSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { launch } from './browser.mjs';
import { caseSeconds, clock } from './estimate.mjs';
import { makePlan, retimed } from './plan.mjs';
import { ENGINE_VERSIONS, makeRecord, mergeSecondPage, quantile, validateResults } from './record.mjs';
import { consoleTable, label, markdown, summarize } from './report.mjs';
import { buildPages, librarySnapshot, ROOT, serve } from './serve.mjs';
import { timeVsError, timeVsLights } from './svg.mjs';

const epsName = (/** @type {number | null} */ e) => (e ? `1/${Math.round(1 / e)}` : 'scene');

/** @param {string[]} argv */
function parseArgs(argv) {
  const o = { mode: /** @type {'tiny' | 'quick' | 'full'} */ ('full'), browser: 'chromium', out: path.join(ROOT, 'bench/results'), lib: /** @type {string | null} */ (null), only: /** @type {string | null} */ (null), merge: false };
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    if (a === '--quick') o.mode = 'quick';
    else if (a === '--tiny') o.mode = 'tiny';
    else if (a === '--full') o.mode = 'full';
    else if (a === '--browser') o.browser = argv[++i];
    else if (a === '--out') o.out = path.resolve(argv[++i]);
    else if (a === '--lib') o.lib = argv[++i];
    else if (a === '--only') o.only = argv[++i];
    else if (a === '--merge') o.merge = true;
    else if (a === '--help' || a === '-h') { console.log('usage: node bench/run.mjs [--quick | --tiny] [--browser chromium|firefox] [--out DIR] [--lib REV] [--only TAG] [--merge]\n  --lib REV: measure the library (src, passes, gl, glsl, scenes) of commit REV instead of the working tree\n  --only TAG: only the groups of that tag (lights, lowres, eps, boxes, grid, skip, hd, three-state, tiny) or whose key starts with it (e.g. lights/plaza/256/)\n  --merge: put this run\'s groups into the existing latest.json of --out (replacing groups of the same key), recorded under merged[]'); process.exit(0); }
    else throw new Error(`unknown argument ${a} (try --help)`);
  }
  return o;
}

const pkgVersion = (/** @type {string} */ name) => JSON.parse(fs.readFileSync(path.join(ROOT, 'node_modules', name, 'package.json'), 'utf8')).version;
/** HEAD's hash, with "+uncommitted" when the library or the bench differ from it. */
function commit() {
  try {
    const h = execSync('git rev-parse HEAD', { cwd: ROOT, encoding: 'utf8' }).trim();
    const dirty = (/** @type {string} */ paths) => !!execSync(`git status --porcelain -- ${paths}`, { cwd: ROOT, encoding: 'utf8' }).trim();
    return { hash: h + (dirty('src passes gl glsl scenes bench') ? '+uncommitted' : ''), libraryDirty: dirty('src passes gl glsl scenes') };
  } catch { return { hash: 'unknown (not a git checkout)', libraryDirty: true }; }
}

/**
 * --only: the groups of a tag, or those whose key starts with the given text (one light count,
 * say: "lights/plaza/256/"), so that one group can be re-run on its own.
 * @template {{tag: string, key: string}} G @param {G[]} groups @param {string} only @param {string} mode
 */
export function selectGroups(groups, only, mode) {
  const kept = groups.filter((g) => g.tag === only || g.key.startsWith(only));
  if (!kept.length) throw new Error(`--only ${only}: no group of the ${mode} plan has that tag or a key starting with it (keys look like ${groups[0]?.key})`);
  return kept;
}

/**
 * Run a plan; returns the result object (also written to o.out).
 * @param {ReturnType<typeof parseArgs>} o
 */
export async function runBench(o) {
  const t0 = Date.now(), started = commit(); // HEAD may move while a long run goes on
  const plan = makePlan(o.mode, o.browser);
  if (o.only) plan.groups = selectGroups(plan.groups, o.only, o.mode);
  Object.assign(ENGINE_VERSIONS, { babylon: `@babylonjs/core ${pkgVersion('@babylonjs/core')}`, playcanvas: `playcanvas ${pkgVersion('playcanvas')}`, 'playcanvas-isq': `playcanvas ${pkgVersion('playcanvas')} (LIGHTFALLOFF_INVERSESQUARED)`, three: `three ${pkgVersion('three')}`, 'three-ours': `three.js ${pkgVersion('three')} + ours (webgl-clustered-lights/three)` });
  let id = 0;
  for (const g of plan.groups) for (const c of g.cases) Object.assign(c, { id: id++, groupKey: g.key });
  const groups = plan.groups.map((g) => ({ ...g, cases: g.cases.filter((/** @type {any} */ c) => !c.skip) })).filter((g) => g.cases.length);
  const total = groups.reduce((s, g) => s + g.cases.length, 0);
  const est = groups.map((g) => (g.noReference ? 0 : caseSeconds({ ...g, method: 'reference' }, plan.protocol, true)) + g.cases.reduce((/** @type {number} */ s, /** @type {any} */ c) => s + caseSeconds(c, plan.protocol, true) + (g.retime && retimed(c) ? caseSeconds(c, plan.protocol, false) : 0), 0));
  console.log(`bench: ${o.mode} run, ${groups.length} groups, ${total} cases (${id - total} not run), methods interleaved frame by frame, browser ${o.browser}; estimate ${clock(est.reduce((a, b) => a + b, 0))}`);
  const snap = o.lib ? librarySnapshot(o.lib) : null;
  if (snap) console.log(`bench: library and scenes from commit ${snap.hash}`);
  const dir = await buildPages({ log: (s) => console.log(`bench: ${s}`), lib: snap?.dir });
  const server = await serve(dir, 'group.html');
  let browser = await launch(/** @type {any} */ (o.browser));
  const browserName = `${browser.name} ${browser.version}`;
  console.log(`bench: ${browserName}`);
  /** @type {Map<number, any>} */ const results = new Map();
  /** @type {Map<string, string>} */ const refNotes = new Map();
  let info = null, spent = 0, spentEst = 0, done = 0;
  try {
    for (const [gi, g] of groups.entries()) {
      const scale = spentEst > 60 ? Math.min(4, Math.max(0.3, spent / spentEst)) : 1;
      const left = est.slice(gi).reduce((a, b) => a + b, 0) * scale;
      console.log(`[group ${gi + 1}/${groups.length}] ${g.scene}, ${g.lights} lights, eps ${epsName(g.eps)}, ${g.width}x${g.height}: cases ${done + 1}-${done + g.cases.length} of ${total} (~${clock(left)} left)`);
      const batch = Math.max(64, Math.floor(2 ** 25 / (g.width * g.height)));
      const pageCase = (/** @type {any} */ c) => ({ page: c.page, scene: c.scene, method: c.method, lights: c.lights, width: c.width, height: c.height, eps: c.eps, ...(c.grid || {}), variant: c.variant || null, profile: c.profile || false, batch, checkBuckets: plan.checkBuckets });
      const cfg = {
        reference: g.noReference ? null : pageCase({ ...g, page: 'ours', method: 'reference', grid: { tileSize: 32, slices: 24, capacity: 126, maskFormat: 'auto' } }),
        methods: g.cases.map(pageCase), protocol: plan.protocol, measure: { image: true, counting: true },
      };
      if (g.noReference) refNotes.set(g.key, g.noReference);
      const ts = Date.now();
      const caseName = (/** @type {number} */ k) => `  case ${done + 1 + k}/${total} ${label(g.cases[k])}`;
      /** @param {number[]} at the group's case of each of the page's methods @param {string} what the measure step */
      const pageLog = (at, what) => (/** @type {string} */ line) => {
        const m = /^(setup|measure) (\d+)(?: (.*))?$/.exec(line);
        if (!m) console.log(line === 'timing' ? `  timing ${at.length} method(s) interleaved${at.length === g.cases.length ? ` (~${clock(est[gi] * scale)} for this group)` : ' (second page)'}` : `  ${line}`);
        else if (m[1] === 'setup' && !m[3]) console.log(`${caseName(at[+m[2]])}: setting up`);
        else if (m[1] === 'setup' && m[3] !== 'done') console.log(`${caseName(at[+m[2]])}: ${m[3]}`);
        else if (m[1] === 'measure') console.log(`${caseName(at[+m[2]])}: ${what}`);
      };
      const relaunch = async (/** @type {any} */ r) => { if (r.failed && /closed|crash|disconnected|Target/i.test(r.failed)) { await browser.close(); browser = await launch(/** @type {any} */ (o.browser)); } };
      const timeout = Math.max(300, 6 * est[gi]) * 1000;
      const r = await browser.runGroup(server.url, cfg, timeout, pageLog(g.cases.map((/** @type {any} */ _, /** @type {number} */ k) => k), 'measuring (lists, culling counts, image error)'));
      await relaunch(r);
      // The rows a target judges, timed again in a page of their own; each keeps its faster page (plan.mjs retimed).
      /** @type {number[]} */ const again = g.retime && !r.failed ? g.cases.flatMap((/** @type {any} */ c, /** @type {number} */ k) => (retimed(c) && r.methods[k] && !r.methods[k].failed ? [k] : [])) : [];
      if (again.length) {
        console.log(`  the head and the peers again, in a second page (timing only; each keeps its faster page)`);
        const r2 = await browser.runGroup(server.url, { reference: null, methods: again.map((/** @type {number} */ k) => cfg.methods[k]), protocol: plan.protocol, measure: { image: false, counting: false } }, timeout, pageLog(again, 'timing done (second page)'));
        await relaunch(r2);
        r.methods = mergeSecondPage(r.methods, again, r2);
      }
      const took = (Date.now() - ts) / 1000;
      spent += took; spentEst += est[gi];
      info ||= r.info || null;
      if (r.reference?.failed) refNotes.set(g.key, `the reference failed: ${r.reference.failed}`);
      g.cases.forEach((/** @type {any} */ c, /** @type {number} */ k) => {
        const m = r.failed ? { failed: `group failed: ${r.failed}` } : r.methods[k] || { failed: 'no result' };
        // The group page's console, and a second page's where the row was timed again (fasterPage).
        results.set(c.id, { ...m, consoleErrors: [...(r.consoleErrors || []), ...(m.consoleErrors || [])] });
        const med = /** @type {number} */ (m.ms?.length ? quantile(m.ms, 0.5) : null); // the record's median (msMedian); printed only when timed
        const pages = m.timedPages ? ` (pages ${m.timedPages.msMedian.map((/** @type {number | null} */ x) => (x === null ? 'failed' : x.toFixed(1))).join(' / ')} ms: page ${m.timedPages.kept} kept)` : '';
        console.log(`${caseName(k)}: ${m.failed ? `FAILED (${m.failed})` : `${med >= 1000 ? `${(med / 1000).toFixed(2)} s` : `${med.toFixed(0)} ms`}/frame, median of ${m.ms.length}${pages}`}`);
      });
      done += g.cases.length;
      console.log(`  group took ${clock(took)}`);
    }
  } finally {
    await browser.close();
    await server.close();
    fs.rmSync(dir, { recursive: true, force: true });
  }
  const cases = plan.groups.flatMap((g) => g.cases).map((c) => makeRecord(c, c.skip ? { failed: c.skip } : results.get(c.id) || { failed: 'not run' }, { refNote: refNotes.get(c.groupKey) }));
  const result = {
    command: `npm run bench${o.mode === 'full' ? '' : ` -- --${o.mode}`}${o.browser !== 'chromium' ? ` --browser ${o.browser}` : ''}${o.only ? ` --only ${o.only}` : ''}`, mode: o.mode,
    browser: browserName, renderer: info?.renderer || 'unknown', userAgent: info?.userAgent || null,
    date: new Date(t0).toISOString(), commit: started.hash,
    library: snap ? `src, passes, gl, glsl, scenes of commit ${snap.hash}` : `working tree${started.libraryDirty ? ' (with uncommitted changes)' : ''}`, durationS: Math.round((Date.now() - t0) / 1000), interleaving: 'frame by frame: every method of a group in its own context in one page, round-robin; where a group retimes (the plaza light sweep, 1280x720), the head and the peers again in a second page, each keeping its faster page (timedPages)', protocol: plan.protocol,
    engines: { ...ENGINE_VERSIONS }, machine: `${(await import('node:os')).cpus().length} cores, no GPU (software WebGL)`,
    cases,
  };
  const measured = { cases: cases.length, durationS: result.durationS };
  if (o.merge) mergeInto(result, path.join(o.out, 'latest.json'));
  /** @type {any} */ (result).summary = summarize(result);
  const problems = validateResults(result);
  if (problems.length) console.log(`bench: schema problems: ${problems.slice(0, 10).join('; ')}`);
  fs.mkdirSync(o.out, { recursive: true });
  fs.writeFileSync(path.join(o.out, 'latest.json'), JSON.stringify(result, null, 1) + '\n');
  fs.writeFileSync(path.join(o.out, 'latest.md'), markdown(result));
  fs.writeFileSync(path.join(o.out, 'time-vs-error.svg'), timeVsError(result));
  fs.writeFileSync(path.join(o.out, 'time-vs-lights.svg'), timeVsLights(result));
  console.log(consoleTable(result));
  console.log(`bench: ${measured.cases} cases in ${clock(measured.durationS)}${o.merge ? ` (merged: ${result.cases.length} cases in the file)` : ''}; wrote ${path.relative(process.cwd(), o.out) || '.'}/latest.{json,md}, time-vs-error.svg, time-vs-lights.svg`);
  return result;
}

/**
 * --merge: the earlier run's cases, minus the groups this run measured again, plus this run's;
 * the earlier run's top-level facts stay, and merged[] says which groups came from which run.
 * Ratios are only ever taken within a group, so groups of two runs may sit in one file.
 * @param {any} result this run @param {string} file the earlier latest.json
 */
function mergeInto(result, file) {
  if (!fs.existsSync(file)) throw new Error(`--merge: no ${file} to merge into`);
  const old = JSON.parse(fs.readFileSync(file, 'utf8'));
  const mine = new Set(result.cases.map((/** @type {any} */ c) => c.group));
  const own = { command: result.command, date: result.date, commit: result.commit, library: result.library, browser: result.browser, durationS: result.durationS, groups: [...mine] };
  const cases = [...old.cases.filter((/** @type {any} */ c) => !mine.has(c.group)), ...result.cases].map((c, id) => ({ ...c, id }));
  const keep = { ...old, merged: [...(old.merged || []), own], cases };
  for (const k of Object.keys(result)) delete result[k];
  Object.assign(result, keep);
  delete result.summary;
  delete result.summaryRewritten; // the merged file's summary is this run's code's
}

if (import.meta.url === `file://${process.argv[1]}`) {
  runBench(parseArgs(process.argv.slice(2))).catch((e) => { console.error(e); process.exit(1); });
}
