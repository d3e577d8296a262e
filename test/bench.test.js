// The benchmark harness end to end on a tiny plan (plaza and indoor, 32 lights, 128x72, every
// method and engine page, and the street view with every "skip" item): `node bench/run.mjs --tiny --out <tmp>` must write the four result
// files, and latest.json must follow the schema. Speed is not asserted; correctness facts that
// hold at any speed are (no false negatives, the bucket grid agrees with the full loop).
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { makePlan, PASS_SPLIT, retimed, SKIP_ITEMS } from '../bench/plan.mjs';
import { ownCosts, parseArgs as probeArgs } from '../bench/probe.mjs';
import { parseArgs as profileArgs } from '../bench/profile.mjs';
import { selectGroups } from '../bench/run.mjs';
import { spatialOrder } from '../bench/pages/scene.js';
import { plazaLights } from '../scenes/plaza.js';
import { forwardFragment } from '../scenes/renderer.js';
import { fasterPage, mergeSecondPage, quantile, validateResults } from '../bench/record.mjs';
import { timeOver } from '../bench/report.mjs';

const ROOT = fileURLToPath(new URL('..', import.meta.url));

describe('bench (tiny run, Chromium)', () => {
  it('writes latest.json (valid schema), latest.md and both plots', () => {
    const out = fs.mkdtempSync(path.join(os.tmpdir(), 'bench-tiny-'));
    const r = spawnSync(process.execPath, ['bench/run.mjs', '--tiny', '--out', out], { cwd: ROOT, encoding: 'utf8', timeout: 240_000 });
    expect(r.status, `${r.stdout}\n${r.stderr}`).toBe(0);
    expect(r.stdout).toMatch(/\[group 1\/\d+\] plaza, 32 lights[\s\S]*case 1\/\d+ gpu-clustered/); // progress lines
    const res = JSON.parse(fs.readFileSync(path.join(out, 'latest.json'), 'utf8'));
    expect(validateResults(res)).toEqual([]);
    expect(res.renderer).toMatch(/\S/);
    const methods = new Set(res.cases.map((/** @type {any} */ c) => c.method));
    for (const m of ['gpu-clustered', 'cpu-clustered', 'brute-force', 'babylon', 'playcanvas', 'three']) expect(methods).toContain(m);
    for (const c of res.cases) {
      expect(c.failed, `case ${c.id} ${c.method}`).toBeNull();
      expect(c.frames).toBeGreaterThanOrEqual(5);
      if (c.method.startsWith('playcanvas')) { expect(c.error).toBeNull(); expect(c.errorNote).toMatch(/not comparable/); }
      else expect(c.error, `${c.method} error`).not.toBeNull();
      if (c.culling) {
        expect(c.culling.falseNegatives).toBe(0);
        if (c.culling.bucketCheck) expect(c.culling.bucketCheck.mismatchedPixels).toBe(0);
      }
    }
    // The tiny plaza group retimes: the head and the peers timed in a second page too, each
    // row's median that of the page it kept; the rest timed once.
    for (const c of res.cases.filter((/** @type {any} */ c) => c.group.startsWith('tiny/plaza/'))) {
      if (!retimed(c)) { expect(c.timedPages, `${c.method} ${c.grid?.name}`).toBeNull(); continue; }
      const p = c.timedPages;
      expect(p?.msMedian, `${c.method} timed twice`).toHaveLength(2);
      expect(p.msMedian.every((/** @type {number} */ x) => x > 0), c.method).toBe(true);
      expect(c.msMedian, c.method).toBe(p.msMedian[p.kept - 1]);
      expect(c.msMedian, c.method).toBe(Math.min(...p.msMedian));
      expect(p.cpuMsMedian.every((/** @type {number} */ x) => x >= 0), c.method).toBe(true);
      // (each page names the method it timed: a second page merged into another row would have
      // failed the run, bench/record.mjs fasterPage)
    }
    expect(res.cases.filter((/** @type {any} */ c) => c.timedPages).map((/** @type {any} */ c) => c.method).sort()).toEqual(['babylon', 'gpu-clustered', 'playcanvas', 'playcanvas-isq']);
    // The pass split variant times every pass and the forward draw between gl.finish() brackets,
    // in any browser: the culling share where there are no timer queries.
    const split = res.cases.find((/** @type {any} */ c) => c.variant?.name === PASS_SPLIT);
    expect(split?.gpuMsByPass?.forward).toBeGreaterThan(0);
    expect(split.gpuMsByPass.compact).toBeGreaterThan(0);
    expect(split.msMedian).toBeGreaterThan(split.gpuMsByPass.forward);
    // Same falloff, same shading: our three methods give one image, so one error.
    const ours = res.cases.filter((/** @type {any} */ c) => c.scene === 'plaza' && ['gpu-clustered', 'cpu-clustered', 'brute-force'].includes(c.method));
    expect(new Set(ours.map((/** @type {any} */ c) => c.error.maxAbs)).size).toBe(1);
    // Issue 7's rows: every item of the plan beside its baseline, exact items with the baseline's error.
    expect(res.summary.skips.map((/** @type {any} */ k) => k.item).sort()).toEqual([...SKIP_ITEMS].sort());
    for (const k of res.summary.skips) {
      expect(k.failed, k.item).toBeNull();
      expect(k.speedup, k.item).toBeGreaterThan(0);
      if (!/lod/.test(k.item)) expect(k.maxAbs, k.item).toBe(k.baselineMaxAbs);
    }
    for (const f of ['time-vs-error.svg', 'time-vs-lights.svg']) expect(fs.readFileSync(path.join(out, f), 'utf8')).toMatch(/^<svg[\s\S]*<\/svg>\s*$/);
    expect(fs.readFileSync(path.join(out, 'latest.md'), 'utf8')).toMatch(/Skip what a scene[\s\S]*\| scene \| lights \|/);
    fs.rmSync(out, { recursive: true, force: true });
  }, 300_000);
});

describe('a method timed in two pages (bench/record.mjs fasterPage)', () => {
  const page = (/** @type {number[]} */ ms, /** @type {number} */ gpu, method = 'gpu-clustered') => ({ method, ms, cpuMs: ms.map((x) => x / 10), warmupFrames: 3, gpuMsByPass: { forward: gpu }, culling: { falseNegatives: 0 } });
  it('keeps the timing of the page with the lower median and the first page\'s measurements', () => {
    const first = { ...page([12, 10, 11], 7), error: { maxAbs: 0.1 } }, second = page([9, 8, 30], 5);
    const r = fasterPage(first, second);
    expect(r.ms).toEqual([9, 8, 30]);
    expect(r.gpuMsByPass).toEqual({ forward: 5 });
    expect(r.error).toEqual({ maxAbs: 0.1 }); // measured in the first page only
    expect(r.timedPages).toEqual({ msMedian: [11, 9], cpuMsMedian: [1.1, 0.9], kept: 2 });
    expect(quantile(r.ms, 0.5)).toBe(9);
    const same = fasterPage(first, page([11, 11, 11], 9)); // a tie keeps the first
    expect(same.ms).toEqual(first.ms);
    expect(same.timedPages.kept).toBe(1);
  });
  it('a failed second page keeps the first page\'s timing and says why', () => {
    const first = page([12, 10, 11], 7);
    const r = fasterPage(first, { failed: 'Error: context lost' });
    expect(r.ms).toBe(first.ms);
    expect(r.timedPages).toEqual({ msMedian: [11, null], cpuMsMedian: [1.1, null], kept: 1, secondFailed: 'Error: context lost' });
  });
  it('merges the second page into the cases it timed, in its order, and refuses another method\'s page', () => {
    const first = [page([10], 1, 'gpu-clustered'), page([30], 2, 'brute-force'), page([14], 3, 'playcanvas'), page([20], 4, 'babylon')];
    const second = { methods: [page([9], 5, 'gpu-clustered'), page([15], 6, 'playcanvas'), page([19], 7, 'babylon')], consoleErrors: ['warning X'] };
    const m = mergeSecondPage(first, [0, 2, 3], second);
    expect(m.map((x) => x.timedPages?.kept ?? null)).toEqual([2, null, 1, 2]);
    expect(m.map((x) => x.ms[0])).toEqual([9, 30, 14, 19]);
    expect(m[2].timedPages.msMedian).toEqual([14, 15]);
    expect(m[1]).toBe(first[1]); // timed once: untouched
    expect(m[0].consoleErrors).toEqual(['warning X']); // the second page's console is kept too
    expect(first[0].timedPages).toBeUndefined(); // the input is not changed
    const failed = mergeSecondPage(first, [0, 2], { failed: 'Error: page crashed' });
    expect(failed.map((x) => x.timedPages?.secondFailed ?? null)).toEqual(['Error: page crashed', null, 'Error: page crashed', null]);
    expect(failed[0].ms).toEqual([10]);
    expect(() => mergeSecondPage(first, [2, 0], second)).toThrow(/fasterPage: the second page timed gpu-clustered, the first playcanvas/);
  });
  it('ratios take like with like: kept medians between two retimed rows, first pages with a row timed once', () => {
    const head = { msMedian: 10, timedPages: { msMedian: [12, 10], kept: 2 } };
    const peer = { msMedian: 14, timedPages: { msMedian: [14, 15], kept: 1 } };
    const once = { msMedian: 18 }; // timed in the first page only, beside the head's 12 ms
    expect(timeOver(peer, head)).toBeCloseTo(1.4, 12);
    expect(timeOver(once, head)).toBeCloseTo(1.5, 12);
    expect(timeOver(peer, once)).toBeCloseTo(14 / 18, 12);
    expect(timeOver({ msMedian: 9 }, { msMedian: 3 })).toBe(3); // neither retimed
    // A row whose second page failed was timed once: against it, first pages.
    expect(timeOver(peer, { msMedian: 12, timedPages: { msMedian: [12, null], kept: 1, secondFailed: 'x' } })).toBeCloseTo(14 / 12, 12);
    expect(timeOver({ msMedian: 13, timedPages: { msMedian: [13, null], kept: 1 } }, head)).toBeCloseTo(13 / 12, 12);
  });
  it('the plan retimes the plaza light sweep and 1280x720, and there the head and the peers only', () => {
    const groups = makePlan('full', 'chromium').groups;
    expect(groups.filter((g) => g.retime).map((g) => g.key)).toEqual([...[256, 1024, 4096, 16384, 65536].map((n) => `lights/plaza/${n}/0.0625/320x180`), 'hd/plaza/4096/0.0625/1280x720']);
    const hd = groups.find((g) => g.tag === 'hd');
    expect(hd?.cases.filter(retimed).map((c) => c.method)).toEqual(['gpu-clustered', 'babylon', 'playcanvas', 'playcanvas-isq']);
    expect(hd?.cases.filter(retimed)[0].grid.name).toBe('head');
  });
});

describe('bench command lines', () => {
  it('--only takes a tag or the start of a group key, and names what it could not find', () => {
    const groups = makePlan('full', 'chromium').groups;
    expect(selectGroups(groups, 'hd', 'full').map((g) => g.key)).toEqual(['hd/plaza/4096/0.0625/1280x720']);
    expect(selectGroups(groups, 'lights/plaza/256/', 'full').map((g) => g.key)).toEqual(['lights/plaza/256/0.0625/320x180']);
    expect(selectGroups(groups, 'lights', 'full').length).toBeGreaterThan(4);
    expect(() => selectGroups(groups, 'lights/plaza/257/', 'full')).toThrow(/--only lights\/plaza\/257\/: no group .* \(keys look like lights\/plaza\/256\//);
  });
  it('profile --peer adds a peer of the benchmark and rejects anything else by name', () => {
    expect(profileArgs(['--peer', 'playcanvas', '--peer', 'brute-force']).peers).toEqual(['playcanvas', 'brute-force']);
    expect(profileArgs([]).peers).toEqual([]);
    expect(() => profileArgs(['--peer', 'unity'])).toThrow(/--peer unity: not a peer; one of babylon, playcanvas, playcanvas-isq, three, brute-force/);
  });
  it('profile --config takes "order": "spatial" or "scene" and rejects anything else by name', () => {
    const o = profileArgs(['--config', 'a={"order":"spatial","prepass":true}', '--config', 'b={"order":"scene"}']);
    expect(o.configs.map((c) => c.options.order)).toEqual(['spatial', 'scene']);
    expect(() => profileArgs(['--config', 'c={"order":"morton"}'])).toThrow(/--config c: order="morton", must be one of scene, spatial/);
  });
  it('profile --config takes "earlyDepth" true or false and rejects anything else by name', () => {
    expect(profileArgs(['--config', 'e={"prepass":true,"earlyDepth":true}']).configs[0].options.earlyDepth).toBe(true);
    expect(() => profileArgs(['--config', 'e={"earlyDepth":"yes"}'])).toThrow(/--config e: earlyDepth="yes", must be true or false/);
  });
  it('probe takes a browser and whole counts, naming a bad value', () => {
    expect(probeArgs([])).toEqual({ browser: 'chromium', frames: 15, statements: 60 });
    expect(probeArgs(['--browser', 'firefox', '--frames', '30', '--statements', '8'])).toEqual({ browser: 'firefox', frames: 30, statements: 8 });
    expect(() => probeArgs(['--browser', 'safari'])).toThrow(/--browser safari: must be one of chromium, firefox/);
    expect(() => probeArgs(['--frames', '0'])).toThrow(/--frames 0: must be a whole number of at least 1/);
    expect(() => probeArgs(['--statements', '2.5'])).toThrow(/--statements 2.5: must be a whole number of at least 1/);
    expect(() => probeArgs(['--fast'])).toThrow(/unknown argument --fast/);
  });
  it('probe costs are each timed draw less its frame without it (the occluder\'s frame for occluded)', () => {
    const m = { empty: 0.3, cheap: 0.5, occluder: 0.6, shaded: 7.5, occluded: 0.7, untaken: 9.5, half: 8.5, zeroTrip: 7.7 };
    const c = ownCosts(m);
    expect(c.shaded).toBeCloseTo(7.0, 12);
    expect(c.occluded).toBeCloseTo(0.1, 12);
    expect(c.untaken).toBeCloseTo(9.0, 12);
    expect(c.half).toBeCloseTo(8.0, 12);
    expect(c.zeroTrip).toBeCloseTo(7.2, 12);
  });
  it('spatialOrder re-indexes the same lights, neighbours in space near in index', () => {
    const lights = plazaLights(4096);
    const sorted = spatialOrder(lights);
    expect(sorted).toHaveLength(lights.length);
    expect(new Set(sorted)).toEqual(new Set(lights)); // a permutation: every light once, none changed
    // Mean distance between consecutive lights: the plaza's own order jumps across it (about half
    // its 100 m side); along the curve, the spacing of 4,096 lights over 100 x 100 m is ~1.6 m.
    const step = (/** @type {typeof lights} */ a) => a.slice(1).reduce((s, l, i) => s + Math.hypot(l.position[0] - a[i].position[0], l.position[2] - a[i].position[2]), 0) / (a.length - 1);
    expect(step(lights)).toBeGreaterThan(40);
    expect(step(sorted)).toBeLessThan(4);
  });
});

describe('timed programs hold the timed path alone (scenes/renderer.js shade)', () => {
  const main = (/** @type {string} */ fs) => fs.slice(fs.indexOf('void main()'));
  it('both paths by default (the tests), clShade alone or clShadeAll alone when asked', () => {
    expect(main(forwardFragment('// chunk'))).toContain('uMode == 1 ? clShadeAll(s) : clShade(s)');
    const clustered = forwardFragment('// chunk', 'clustered'), all = forwardFragment('// chunk', 'all');
    expect(main(clustered)).toContain('clShade(s)');
    expect(clustered).not.toContain('clShadeAll');
    expect(clustered).not.toContain('uMode');
    expect(main(all)).toContain('clShadeAll(s)');
    expect(main(all)).not.toMatch(/clShade\(/);
  });
  it('any other value is a named RangeError, inherited names included', () => {
    for (const bad of ['brute', 'toString', '', 'Both']) {
      expect(() => forwardFragment('// chunk', /** @type {any} */ (bad))).toThrow(RangeError);
      expect(() => forwardFragment('// chunk', /** @type {any} */ (bad))).toThrow(/shade=.*must be one of both, clustered, all/);
    }
  });
});
