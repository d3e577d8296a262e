// The cross-engine pixel suite: the same page (test/engines/page, built against dist/), the
// same scenes and the same checks in Chromium, Firefox ESR and WebKitGTK; only the driver
// differs (test/engines/drivers). One file, engines in a fixed order, so `npm run goldens`
// writes the shared goldens from the reference engine before the others compare against them.
//
// An engine that is not installed is skipped with a loud line saying how to install it, unless
// CL_REQUIRE_ENGINES=1 (set by .ci/run): then its absence is a failure. CL_UPDATE_GOLDENS=1
// (npm run goldens) rewrites goldens on purpose; a missing golden otherwise fails.
// Run facts (versions, renderer, mask format, results) go to test-results/engines/facts.json.
import fs from 'node:fs';
import path from 'node:path';
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import { buildPage } from './build.mjs';
import { RESULTS, TOLERANCE, checkScene } from './checks.mjs';
import { channelDiff } from './images.mjs';
import { ENGINES, skipLine } from './drivers/engines.mjs';
import { KNOWN_ISSUES } from './knownIssues.js';
import { SCENES } from './scenes.js';
import { serve } from './server.mjs';

const REQUIRED = process.env.CL_REQUIRE_ENGINES === '1';
const UPDATE = process.env.CL_UPDATE_GOLDENS === '1';
const FACTS = path.join(RESULTS, 'facts.json');
const ONLY = (process.env.CL_ENGINES || '').split(',').filter(Boolean); // e.g. CL_ENGINES=webkit while debugging
// e.g. CL_SCENES=three-forward-float npm run goldens: write the golden of a new scene only
const ONLY_SCENES = (process.env.CL_SCENES || '').split(',').filter(Boolean);
const NAMES = SCENES.map((s) => s.name).filter((n) => !ONLY_SCENES.length || ONLY_SCENES.includes(n));

/** @type {{url: string, close: () => Promise<void>} | undefined} */ let server;
const facts = { generated: new Date().toISOString(), tolerance: TOLERANCE, update: UPDATE, knownIssues: KNOWN_ISSUES, engines: /** @type {Record<string, any>} */ ({}) };
/** @type {Map<string, Map<string, import('./images.mjs').Image>>} scene -> engine -> clustered image, to measure engines against each other */
const images = new Map();
const saveFacts = () => { fs.mkdirSync(RESULTS, { recursive: true }); fs.writeFileSync(FACTS, JSON.stringify(facts, null, 2)); };

beforeAll(async () => {
  fs.rmSync(path.join(RESULTS, 'failures'), { recursive: true, force: true });
  server = await serve(await buildPage(path.join(RESULTS, 'page')));
}, 120_000);
afterAll(async () => { saveFacts(); await server?.close(); });

for (const engine of ENGINES.filter((e) => !ONLY.length || ONLY.includes(e.name))) {
  const missing = engine.missing();
  const version = missing.length ? 'not installed' : engine.packageVersion();
  if (missing.length) {
    console.warn(skipLine(engine));
    facts.engines[engine.name] = { title: engine.title, skipped: true, missing, install: engine.install };
    if (REQUIRED) test(`${engine.title} is installed (CL_REQUIRE_ENGINES=1)`, () => { throw new Error(skipLine(engine)); });
    else describe.skip(`${engine.title}: NOT INSTALLED, skipped (${engine.install})`, () => { test.each(NAMES)('%s', () => {}); });
    continue;
  }

  describe(`${engine.title} ${version} (${engine.driver})`, () => {
    /** @type {import('./drivers/engines.mjs').Session | undefined} */ let session;
    const f = { title: engine.title, pkg: engine.pkg, packageVersion: version, driver: engine.driver, skipped: false, scenes: /** @type {Record<string, any>} */ ({}), passed: 0, failed: 0 };
    facts.engines[engine.name] = f;
    let t0 = 0;

    beforeAll(async () => {
      t0 = performance.now();
      session = await engine.launch(/** @type {any} */ (server).url);
      f.version = session.version;
      f.launchMs = Math.round(performance.now() - t0);
      f.info = await session.call('info');
      if (session.extra) Object.assign(f, await session.extra());
    }, 180_000);

    afterAll(async () => {
      await session?.close();
      f.totalMs = Math.round(performance.now() - t0);
      f.extensionsUsed = [...new Set(Object.values(f.scenes).flatMap((s) => s.extensionsUsed || []))].sort();
      const fps = Object.values(f.scenes).filter((s) => s.refPairs !== undefined);
      const ref = fps.reduce((a, s) => a + s.refPairs, 0), extra = fps.reduce((a, s) => a + s.extraPairs, 0);
      f.lists = { refPairs: ref, extraPairs: extra, falsePositiveRatio: ref ? (ref + extra) / ref : 1, falseNegatives: fps.reduce((a, s) => a + s.falseNegatives, 0) };
      saveFacts();
      console.log(`[engines] ${engine.title} ${f.version ?? version}: ${f.passed}/${NAMES.length} scenes pass` +
        `${f.failed ? `, ${f.failed} FAIL` : ''}; renderer ${f.info?.UNMASKED_RENDERER_WEBGL}; auto mask format ${f.info?.auto?.maskFormat}; ` +
        `lists: ${f.lists.falseNegatives} false negatives, false-positive ratio ${f.lists.falsePositiveRatio.toFixed(5)} ` +
        `(${extra} extra of ${ref} pairs); ${(f.totalMs / 1000).toFixed(1)} s`);
    });

    test('WebGL2 comes up and the library starts (auto and rgba8 self-tests)', () => {
      const info = f.info;
      expect(info.error, info.stack).toBeUndefined();
      expect(info.auto.selfTest[info.auto.maskFormat].ok).toBe(true);
      expect(info.rgba8SelfTest.ok, info.rgba8SelfTest.reason).toBe(true);
      expect(info.glError).toBe(0);
    });

    test.each(NAMES)('%s', async (name) => {
      const s0 = performance.now();
      const r = await /** @type {any} */ (session).call('scene', name);
      const ms = Math.round(performance.now() - s0);
      const { problems, facts: sf, image } = checkScene(engine.name, r, { update: UPDATE });
      if (image) {
        const seen = images.get(name) || new Map();
        sf.vsEngines = Object.fromEntries([...seen].filter(([, im]) => im.width === image.width && im.height === image.height)
          .map(([other, im]) => { const d = channelDiff(image, im); return [other, { maxDiff: d.maxDiff, diffPixels: d.diffPixels, over2: d.over2, pixels: d.pixels }]; }));
        images.set(name, seen.set(engine.name, image));
      }
      f.scenes[name] = { ...sf, ms, ok: problems.length === 0, problems };
      if (problems.length) f.failed++; else f.passed++;
      const g = sf.golden ? `golden ${sf.golden.action ?? `${sf.golden.mismatched}/${sf.golden.allowed} px`}` : 'no golden';
      console.log(`[${engine.name}] ${name}: ${problems.length ? 'FAIL' : 'ok'} (${sf.maskFormat}, fp ${sf.falsePositiveRatio?.toFixed(4)}, ` +
        `vs brute ${sf.vsBrute?.diffPixels} px, ${g}, ${ms} ms)`);
      const log = r.error && session?.log.length ? `\n  last browser output:\n    ${session.log.slice(-15).join('\n    ')}` : '';
      if (problems.length) throw new Error(`${engine.title} ${f.version ?? version}, scene ${name}:\n  ${problems.join('\n  ')}${log}`);
    });
  });
}
