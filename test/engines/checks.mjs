// The checks of one scene result, identical for every engine: the page measures, this decides.
//   1. no page error, gl.getError() === NO_ERROR after everything (checkErrors: true inside)
//   2. clustered image == brute-force image of the same engine: max channel difference <= 1
//      (1/255) and >= 99.99 % identical pixels; the scene must not be (nearly) black
//   3. GPU lists vs the CPU reference: zero false negatives, ascending, false positives reported
//   4. overflow exercised where the scene asks for it, absent elsewhere
//   5. no NaN/Inf pixel (float render target), unless a known library issue says otherwise
//   6. golden PNG within TOLERANCE; per-engine golden where one exists
//   7. three.js scenes (page/three.js): the adapter's image against three.js's own forward
//      image of the same lights, within TOLERANCE (issue 14), and no shader error
// Failures write actual/expected/diff PNGs to a folder that the error message names.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { knownIssue } from './knownIssues.js';
import { channelDiff, diffImage, fromReadback, goldenDiff, readPng, writePng } from './images.mjs';

export const GOLDENS = fileURLToPath(new URL('./goldens/', import.meta.url));
export const RESULTS = path.resolve(GOLDENS, '../../../test-results/engines');

/**
 * Golden tolerance (pixelmatch 8): a pixel mismatches when its OKLab HyAB distance to the
 * golden exceeds 0.1 (pixelmatch's default; anti-aliased pixels are not excused), and at most
 * 0.2 % of the pixels may mismatch. Measured: SwiftShader (Chromium) and llvmpipe (Firefox,
 * WebKit) differ in rasterization at sub-pixel geometry (far box edges) and by 1-2 LSB in
 * lighting; the worst scene mismatches 0.07 % at this threshold.
 */
export const TOLERANCE = Object.freeze({ threshold: 0.1, maxFraction: 0.002 });
export const REFERENCE_ENGINE = 'chromium'; // shared goldens come from it; the others keep their own only when beyond TOLERANCE

/** @param {string} engine @param {string} scene */
export function goldenPaths(engine, scene) {
  return { shared: path.join(GOLDENS, `${scene}.png`), own: path.join(GOLDENS, engine, `${scene}.png`) };
}

/** @param {string} dir @param {import('./images.mjs').Image} actual @param {import('./images.mjs').Image} expected @param {import('./images.mjs').Image | null} [diff] */
function writeArtifacts(dir, actual, expected, diff) {
  writePng(path.join(dir, 'actual.png'), actual);
  writePng(path.join(dir, 'expected.png'), expected);
  writePng(path.join(dir, 'diff.png'), diff && diff.width === actual.width ? diff : diffImage(actual, expected));
  return path.relative(process.cwd(), dir) || dir;
}

/** @param {import('./images.mjs').Image} a @param {import('./images.mjs').Image} b */
const samePixels = (a, b) => a.width === b.width && a.height === b.height && Buffer.compare(Buffer.from(a.data), Buffer.from(b.data)) === 0;

/**
 * @param {string} engine @param {any} r the page's scene result
 * @param {{update?: boolean, log?: (s: string) => void}} [o] update: (re)write goldens on purpose (npm run goldens)
 * @returns {{problems: string[], facts: Record<string, any>, image?: import('./images.mjs').Image}}
 */
export function checkScene(engine, r, o = {}) {
  const log = o.log || console.log;
  /** @type {string[]} */ const problems = [];
  if (r.error) return { problems: [`page error: ${r.error}\n${r.stack || ''}`], facts: { error: r.error } };
  const fail = path.join(RESULTS, 'failures', engine, r.name);
  const facts = {
    width: r.width, height: r.height, lights: r.lights, maskFormat: r.maskFormat, capacity: r.capacity,
    falsePositiveRatio: r.lists.falsePositiveRatio, refPairs: r.lists.refPairs, extraPairs: r.lists.extraPairs,
    falseNegatives: r.lists.falseNegatives, overflowed: r.stats.overflowed, maxPerCluster: r.stats.maxPerCluster,
    nonFinite: r.nonFinite ? r.nonFinite.count : null, extensionsUsed: Object.keys(r.extensionsRequested).filter((k) => r.extensionsRequested[k]),
  };

  if (r.glError !== 0) problems.push(`gl.getError() = 0x${r.glError.toString(16)} after the scene, want NO_ERROR`);

  const clustered = fromReadback(r.clustered, r.width, r.height), brute = fromReadback(r.brute, r.width, r.height);
  const vs = channelDiff(clustered, brute);
  Object.assign(facts, { vsBrute: { maxDiff: vs.maxDiff, diffPixels: vs.diffPixels }, litFraction: vs.litFraction });
  if (vs.maxDiff > 1 || vs.identicalFraction < 0.9999) {
    const where = writeArtifacts(path.join(fail, 'clustered-vs-brute-force'), clustered, brute);
    problems.push(`clustered != brute force: max channel difference ${vs.maxDiff}/255, ${vs.diffPixels} of ${vs.pixels} pixels differ ` +
      `(allowed: <= 1/255 on >= 99.99 % identical). Images: ${where}/ (actual = clustered, expected = brute force)`);
  }
  if (vs.litFraction < 0.05) problems.push(`only ${(100 * vs.litFraction).toFixed(1)} % of the pixels are lit: the scene tests nothing`);
  if (r.forward) {
    const forward = fromReadback(r.forward, r.width, r.height);
    const d = goldenDiff(clustered, forward, { threshold: TOLERANCE.threshold, maxPixels: Math.floor(TOLERANCE.maxFraction * r.width * r.height) });
    facts.vsThreeForward = { mismatched: d.mismatched, maxDiff: d.maxDiff };
    if (!d.ok) {
      const where = writeArtifacts(path.join(fail, 'adapter-vs-three-forward'), clustered, forward, d.diff);
      problems.push(`adapter != three.js forward: ${d.mismatched} pixels over pixelmatch ${TOLERANCE.threshold} (allowed ${100 * TOLERANCE.maxFraction} %), ` +
        `max channel difference ${d.maxDiff}. Images: ${where}/ (actual = adapter, expected = three.js forward)`);
    }
    if (r.shaderErrors?.length) problems.push(`three.js shader errors: ${r.shaderErrors.join('\n')}`);
  }

  const l = r.lists;
  if (l.falseNegatives || l.unordered || l.examples.length) {
    problems.push(`GPU lists vs CPU reference: ${l.falseNegatives} false negatives, ${l.unordered} out of order; ${l.examples.join('; ')}`);
  }
  if (!(l.falsePositiveRatio < 1.02)) problems.push(`false-positive ratio ${l.falsePositiveRatio} (the float32 margins should add only a few pairs)`);
  if (r.expectOverflow && !(r.stats.overflowed > 0)) problems.push('the scene should overflow a cluster record (mask-walk path) but none overflowed');
  if (!r.expectOverflow && r.stats.overflowed) problems.push(`${r.stats.overflowed} clusters overflowed in a scene that should not`);

  const issue = knownIssue(engine, r.name);
  /** @type {Uint8Array | undefined} */ let ignore;
  if (r.nonFinite && issue) {
    if (r.nonFinite.count === 0) problems.push(`known issue ${issue.id} no longer reproduces here: delete it from test/engines/knownIssues.js (and run npm run goldens)`);
    else {
      ignore = new Uint8Array(Buffer.from(r.nonFinite.mask, 'base64'));
      log(`!!! [${engine}] ${r.name}: KNOWN LIBRARY BUG ${issue.id}: ${r.nonFinite.count} NaN/Inf pixels (excluded from the golden check). ${issue.what}`);
    }
    facts.knownIssue = issue.id;
  } else if (r.nonFinite && r.nonFinite.count) {
    problems.push(`${r.nonFinite.count} pixels are NaN or infinite (read from an RGBA32F render of the clustered pass)`);
  }

  const g = goldenPaths(engine, r.name);
  const allowed = Math.floor(TOLERANCE.maxFraction * r.width * r.height);
  const tol = { threshold: TOLERANCE.threshold, maxPixels: allowed, ignoreMask: ignore };
  if (o.update) {
    if (problems.length) problems.push('golden NOT written: the render failed the checks above');
    else facts.golden = updateGolden(engine, clustered, g, tol, log);
  } else {
    const file = fs.existsSync(g.own) ? g.own : g.shared;
    const expected = readPng(file);
    if (!expected) problems.push(`no golden ${path.relative(process.cwd(), g.shared)}: create goldens on purpose with \`npm run goldens\``);
    else {
      const d = goldenDiff(clustered, expected, tol);
      facts.golden = { file: path.relative(GOLDENS, file), mismatched: d.mismatched, allowed, maxDiff: d.maxDiff };
      if (!d.ok) {
        const where = writeArtifacts(path.join(fail, 'golden'), clustered, expected, d.diff);
        problems.push(`golden ${path.relative(GOLDENS, file)}: ${d.mismatched} pixels mismatch (allowed ${allowed}: pixelmatch threshold ` +
          `${TOLERANCE.threshold}, ${100 * TOLERANCE.maxFraction} % of pixels), max channel difference ${d.maxDiff}. Images: ${where}/`);
      }
    }
  }
  return { problems, facts, image: clustered };
}

/**
 * npm run goldens: the reference engine writes the shared golden; another engine keeps its own
 * golden only when it differs from the shared one beyond the tolerance, and says so loudly.
 * @param {string} engine @param {import('./images.mjs').Image} img @param {{shared: string, own: string}} g
 * @param {{threshold: number, maxPixels: number, ignoreMask?: Uint8Array}} tol @param {(s: string) => void} log
 */
function updateGolden(engine, img, g, tol, log) {
  const put = (file) => {
    const old = readPng(file);
    if (old && samePixels(old, img)) return 'unchanged';
    writePng(file, img);
    log(`[goldens] ${old ? 'rewrote' : 'wrote'} ${path.relative(process.cwd(), file)}`);
    return old ? 'rewritten' : 'written';
  };
  if (engine === REFERENCE_ENGINE) return { file: path.relative(GOLDENS, g.shared), action: put(g.shared) };
  const shared = readPng(g.shared);
  if (!shared) throw new Error(`no shared golden ${g.shared}: ${REFERENCE_ENGINE} must run first (npm run goldens runs every installed engine)`);
  const d = goldenDiff(img, shared, tol);
  if (d.ok) {
    if (fs.existsSync(g.own)) { fs.rmSync(g.own); log(`[goldens] removed ${path.relative(process.cwd(), g.own)}: within tolerance of the shared golden`); }
    return { file: path.relative(GOLDENS, g.shared), action: 'shared', mismatched: d.mismatched };
  }
  log(`!!! [goldens] ${engine} differs from the shared golden by ${d.mismatched} pixels (allowed ${tol.maxPixels}): ` +
    `keeping a per-engine golden; explain why in docs/browsers.md`);
  return { file: path.relative(GOLDENS, g.own), action: put(g.own), mismatched: d.mismatched };
}
