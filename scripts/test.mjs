// `npm test`: build dist/ (what the tests import), type-check the JSDoc, then run every test
// project with vitest. Browsers come from Debian packages; when Chromium is missing and we are
// root with apt-get, they are installed (scripts/install-browsers.sh), otherwise we say how.
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';

const run = (cmd, args, env = {}) => {
  console.log(`\n[test] ${cmd} ${args.join(' ')}`);
  const r = spawnSync(cmd, args, { stdio: 'inherit', env: { ...process.env, ...env } });
  return r.status ?? 1;
};
const has = (p) => fs.existsSync(p);

if (!has('/usr/bin/chromium') && !process.env.CHROMIUM_PATH) {
  if (process.getuid?.() === 0 && has('/usr/bin/apt-get')) run('bash', ['scripts/install-browsers.sh']);
  if (!has('/usr/bin/chromium')) {
    console.error('\n[test] Chromium is missing: install it with `sudo bash scripts/install-browsers.sh` (Debian) or set CHROMIUM_PATH.');
    process.exit(1);
  }
}

for (const [cmd, args] of [['npm', ['run', 'build']], ['npm', ['run', 'typecheck']]]) {
  const code = run(cmd, args);
  if (code) { console.error(`[test] ${cmd} ${args.join(' ')} failed (exit ${code})`); process.exit(code); }
}
const code = run('npx', ['vitest', 'run', ...process.argv.slice(2)]);
process.exit(code);
