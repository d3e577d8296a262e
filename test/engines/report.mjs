// The browser support table, made from measurements: reads test-results/engines/facts.json
// (written by the engine suite) and prints one line per engine, or the markdown of
// docs/browsers.md. Node built-ins only.
//   node test/engines/report.mjs                  summary lines
//   node test/engines/report.mjs --require-all    ... and exit 1 unless every engine ran and passed (.ci/run)
//   node test/engines/report.mjs --since <ms>     ... and exit 1 if the facts are older (stale run)
//   node test/engines/report.mjs --write docs/browsers.md
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const ROOT = fileURLToPath(new URL('../..', import.meta.url));
const FACTS = path.join(ROOT, 'test-results/engines/facts.json');
const ORDER = ['chromium', 'firefox', 'webkit'];
const args = process.argv.slice(2);
const opt = (k) => { const i = args.indexOf(k); return i < 0 ? undefined : args[i + 1] ?? ''; };

if (!fs.existsSync(FACTS)) {
  console.error(`[engines] no ${path.relative(ROOT, FACTS)}: the engine suite did not run`);
  process.exit(1);
}
const facts = JSON.parse(fs.readFileSync(FACTS, 'utf8'));
if (opt('--since') && Date.parse(facts.generated) < Number(opt('--since'))) {
  console.error(`[engines] ${path.relative(ROOT, FACTS)} is from an earlier run (${facts.generated}): the engine suite did not run now`);
  process.exit(1);
}

/** @param {any} e */
const sceneList = (e) => Object.entries(e.scenes || {});
/** @param {any} e */
function result(e) {
  if (!e) return 'not run';
  if (e.skipped) return `SKIPPED: not installed (${e.install})`;
  const n = sceneList(e).length, bad = sceneList(e).filter(([, s]) => !s.ok).map(([k]) => k);
  const known = [...new Set(sceneList(e).map(([, s]) => s.knownIssue).filter(Boolean))];
  return `${bad.length ? `FAIL ${bad.length}/${n} (${bad.join(', ')})` : `PASS ${n}/${n} scenes`}` +
    `${known.length ? `; known library bug ${known.join(', ')} in ${sceneList(e).filter(([, s]) => s.knownIssue).map(([k]) => k).join(', ')}` : ''}`;
}
/** @param {any} e */
const passed = (e) => e && !e.skipped && sceneList(e).length > 0 && sceneList(e).every(([, s]) => s.ok) && e.info && !e.info.error;
/** @param {any} e */
const rgba8Only = (e) => sceneList(e).filter(([, s]) => s.maskFormat === 'rgba8').every(([, s]) => !s.extensionsUsed.length);
/** @param {any} e */
function renderer(e) {
  const r = e.info?.UNMASKED_RENDERER_WEBGL ?? '?';
  const libs = e.glLibrariesMapped || [];
  if (!libs.length) return r;
  const llvmpipe = libs.some((l) => /swrast_dri|libgallium/.test(l)) && libs.some((l) => /LLVM/.test(l));
  return `${r} (masked by WebKit; its processes map ${libs.join(', ')}${llvmpipe ? ': Mesa llvmpipe' : ''})`;
}

/** @param {string[]} cells */
const row = (cells) => `| ${cells.map((c) => String(c).replace(/\|/g, '\\|')).join(' | ')} |`;

/** Cross-engine image differences, measured by the suite (clustered images, scene by scene). @param {any[]} rows */
function crossEngine(rows) {
  const out = [];
  for (let i = 0; i < rows.length; i++) for (let j = 0; j < i; j++) {
    const a = rows[i], b = rows[j], k = ORDER.find((n) => facts.engines[n] === b);
    // scenes with the known NaN bug in either engine would only measure the bug
    const d = sceneList(a).filter(([n, s]) => !s.knownIssue && !b.scenes?.[n]?.knownIssue).map(([, s]) => s.vsEngines?.[k]).filter(Boolean);
    if (!d.length) continue;
    const same = d.filter((x) => x.diffPixels === 0).length, all = d.reduce((t, x) => t + x.pixels, 0);
    const pct = (key) => (100 * d.reduce((t, x) => t + (x[key] ?? 0), 0) / all).toFixed(2);
    out.push(`${a.title} vs ${b.title}: ${same}/${d.length} scenes bit-identical` +
      (same < d.length ? ` (${pct('diffPixels')} % of the pixels differ, ${pct('over2')} % by more than 2/255, max ${Math.max(...d.map((x) => x.maxDiff))}/255)` : ''));
  }
  return out;
}

function markdown() {
  const issues = facts.knownIssues || [];
  const rows = ORDER.map((k) => facts.engines[k]).filter(Boolean), ran = rows.filter((e) => !e.skipped);
  const tol = facts.tolerance;
  const table = [
    '| engine | version tested | renderer (UNMASKED_RENDERER_WEBGL) | mask format chosen | extensions used | result |',
    '|---|---|---|---|---|---|',
    ...rows.map((e) => e.skipped ? row([e.title, 'not installed', '', '', '', `skipped (${e.install})`]) : row([
      `${e.title} (Debian \`${e.pkg}\`)`, e.packageVersion || e.version, renderer(e),
      `${e.info.auto.maskFormat} (self-test: float ${e.info.auto.selfTest.float?.ok ? 'passes' : 'fails'}, rgba8 ${e.info.rgba8SelfTest.ok ? 'passes' : 'fails'})`,
      `${e.extensionsUsed.map((x) => `\`${x}\``).join(', ') || 'none'}${rgba8Only(e) ? ' (float masks only; RGBA8 needs none)' : ''}`,
      `${result(e)}; lists: ${e.lists.falseNegatives} false negatives, false-positive ratio ${e.lists.falsePositiveRatio.toFixed(5)}`,
    ])),
  ];
  const names = [...new Set(rows.flatMap((e) => Object.keys(e.scenes || {})))];
  const per = [
    `| scene | ${ran.map((e) => e.title).join(' | ')} |`,
    `|---|${ran.map(() => '---|').join('')}`,
    ...names.map((n) => `| ${n} | ${ran.map((e) => {
      const s = e.scenes?.[n];
      if (!s) return '-';
      if (s.error) return `**FAIL**: ${s.error}`;
      const g = s.golden ? `golden ${s.golden.mismatched ?? 0}/${s.golden.allowed ?? '-'} px` : 'no golden';
      return `${s.ok ? 'pass' : '**FAIL**'}: ${s.maskFormat}, ${s.lights} lights, FP ${s.falsePositiveRatio.toFixed(4)}, ${g}` +
        `${s.overflowed ? `, ${s.overflowed} overflowed` : ''}${s.knownIssue ? `, ${s.nonFinite} NaN px (known bug)` : ''}, ${(s.ms / 1000).toFixed(1)} s`;
    }).join(' | ')} |`),
  ];
  const all = ran.flatMap((e) => sceneList(e).map(([, s]) => s)).filter((s) => s.vsBrute);
  const bruteMax = Math.max(0, ...all.map((s) => s.vsBrute.maxDiff)), bruteDiff = all.reduce((t, s) => t + s.vsBrute.diffPixels, 0);
  const own = ran.flatMap((e) => sceneList(e).filter(([, s]) => s.golden?.file?.includes('/')).map(([n]) => `${e.title} ${n}`));
  const goldens = own.length ? `Per-engine goldens: ${own.join(', ')} (beyond the tolerance of the shared golden).`
    : 'One set of goldens (made in Chromium) serves all three engines: none needed its own.';
  const timing = ran.map((e) => `${e.title} ${(e.totalMs / 1000).toFixed(0)} s (launch ${(e.launchMs / 1000).toFixed(0)} s)`).join(', ');
  return `# Browser support

Measured by the cross-engine pixel suite (\`test/engines/\`, part of \`npm test\`) on ${facts.generated.slice(0, 10)},
Debian 12, no GPU: every engine renders WebGL2 in software. Generated from
\`test-results/engines/facts.json\` by \`node test/engines/report.mjs --write docs/browsers.md\`.

${table.join('\n')}

Drivers: ${ran.map((e) => `${e.title}: ${e.driver}`).join('; ')}.

Every engine loads the same page (built against the published \`dist/\`), runs the same ${names.length}
scenes and applies the same checks; only the driver differs. In every engine and scene:

- the clustered image equals that engine's brute-force image (required: max channel difference
  <= 1/255 on >= 99.99 % identical pixels; measured: max difference ${bruteMax}, ${bruteDiff} differing pixels in total);
- the GPU cluster lists, read back, equal the CPU reference: 0 false negatives, ascending; the
  false-positive ratio (GPU pairs / exact pairs) is in the table;
- no pixel is NaN or infinite (the clustered pass rendered once more into an RGBA32F target)${issues.length ? ', except where the known library bug below makes them' : ''};
- gl.getError() is NO_ERROR after the scene (the library runs with \`checkErrors: true\`);
- the image matches its golden PNG: pixelmatch threshold ${tol.threshold} (OKLab HyAB distance, anti-aliased
  pixels not excused), at most ${100 * tol.maxFraction} % of the pixels mismatching. ${goldens}

Measured between engines (clustered images${issues.length ? '; scenes with the known bug left out' : ''}): ${crossEngine(ran).join('; ')}. SwiftShader and Mesa llvmpipe
rasterize sub-pixel geometry (distant box edges) differently and round lighting by 1-2 LSB;
the golden tolerance covers that, and nothing more.

Time per engine (launch + ${names.length + 1} tests, on 2 shared cores): ${timing}.

## Library bugs found by this suite

- **brdf-pow-negative-nan** (fixed): with a light at the eye, \`glsl/brdf.glsl\` raised a
  slightly negative base to the 5th power (\`pow(1.0 - VdotH, 5.0)\`, VdotH rounding to 1 + ulp);
  Mesa llvmpipe returns NaN there (black pixels in Firefox and WebKit), SwiftShader a finite value,
  so Chromium-only tests never saw it. VdotH and NdotH are now clamped to [0, 1].
${issues.length ? `
Open:

${issues.map((k) => `- **${k.id}** (${k.engines.join(', ')}; scenes ${k.scenes.join(', ')}): ${k.what}`).join('\n')}

Their scenes still pass every exact check; the suite asserts that the NaN pixels are still there
(so a fix is noticed) and leaves only those pixels out of the golden comparison.
` : ''}
## Per scene

${per.join('\n')}
`;
}

const lines = ORDER.map((k) => {
  const e = facts.engines[k];
  if (!e) return `[engines] ${k}: not run`;
  if (e.skipped) return `[engines] ${e.title}: ${result(e)}`;
  return `[engines] ${e.title} ${e.version}: ${result(e)} | renderer ${e.info?.UNMASKED_RENDERER_WEBGL} | auto mask format ${e.info?.auto?.maskFormat}` +
    ` | lists: ${e.lists?.falseNegatives} false negatives, false-positive ratio ${e.lists?.falsePositiveRatio?.toFixed(5)} | ${(e.totalMs / 1000).toFixed(0)} s`;
});

if (opt('--write') !== undefined) {
  const file = path.resolve(ROOT, opt('--write') || 'docs/browsers.md');
  fs.mkdirSync(path.dirname(file), { recursive: true });
  fs.writeFileSync(file, markdown());
  console.log(`[engines] wrote ${path.relative(ROOT, file)}`);
} else {
  console.log(`\n[engines] cross-engine pixel suite (${facts.generated}):\n${lines.join('\n')}`);
}
if (args.includes('--require-all')) {
  const bad = ORDER.filter((k) => !passed(facts.engines[k]));
  if (bad.length) { console.error(`[engines] FAILED: ${bad.join(', ')} did not pass (or were skipped); CI requires all three engines`); process.exit(1); }
  console.log('[engines] all three engines ran and passed');
}
