// `npm test`: build dist/ (what the tests import), type-check the JSDoc, then run every test
// project with vitest (vitest.config.js): Node, Chromium (browser mode), and the cross-engine
// pixel suite (Chromium, Firefox ESR, WebKitGTK over one page, test/engines/). Browsers come
// from Debian packages; when Chromium is missing and we are root with apt-get, they are
// installed (scripts/install-browsers.sh), otherwise we say how. A missing Firefox or WebKit
// is skipped with a loud line (CL_REQUIRE_ENGINES=1, set by .ci/run, makes it a failure).
//
// `node scripts/test.mjs --update-goldens` (npm run goldens): build, then run only the engine
// suite with CL_UPDATE_GOLDENS=1, which rewrites the golden PNGs on purpose.
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import { ENGINES, skipLine } from '../test/engines/drivers/engines.mjs';

const run = (cmd, args, env = {}) => {
  console.log(`\n[test] ${cmd} ${args.join(' ')}`);
  const r = spawnSync(cmd, args, { stdio: 'inherit', env: { ...process.env, ...env } });
  return r.status ?? 1;
};
const has = (p) => fs.existsSync(p);
const args = process.argv.slice(2);
const updateGoldens = args.includes('--update-goldens');
const started = Date.now();

if (!has('/usr/bin/chromium') && !process.env.CHROMIUM_PATH) {
  if (process.getuid?.() === 0 && has('/usr/bin/apt-get')) run('bash', ['scripts/install-browsers.sh']);
  if (!has('/usr/bin/chromium')) {
    console.error('\n[test] Chromium is missing: install it with `sudo bash scripts/install-browsers.sh` (Debian) or set CHROMIUM_PATH.');
    process.exit(1);
  }
}
for (const e of ENGINES) if (e.missing().length) console.warn(skipLine(e));

if (updateGoldens) run('node', ['scripts/ensure-deps.mjs']);
for (const [cmd, a] of updateGoldens ? [['npm', ['run', 'build']]] : [['npm', ['run', 'build']], ['npm', ['run', 'typecheck']]]) {
  const code = run(cmd, a);
  if (code) { console.error(`[test] ${cmd} ${a.join(' ')} failed (exit ${code})`); process.exit(code); }
}
const code = updateGoldens
  ? run('npx', ['vitest', 'run', '--project', 'engines', ...args.filter((a) => a !== '--update-goldens')], { CL_UPDATE_GOLDENS: '1' })
  : run('npx', ['vitest', 'run', ...args]);
// One line per engine (version, renderer, result) from the facts the suite wrote in this run.
const facts = 'test-results/engines/facts.json';
if (has(facts) && fs.statSync(facts).mtimeMs >= started) spawnSync('node', ['test/engines/report.mjs'], { stdio: 'inherit' });
process.exit(code);
