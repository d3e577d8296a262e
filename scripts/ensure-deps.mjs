// Runs before `npm start` and `npm test` (npm's pre-scripts): on a fresh clone it installs the
// locked npm dependencies, so each README command does its whole set-up. Node built-ins only.
import { execSync } from 'node:child_process';
import fs from 'node:fs';

const lock = 'package-lock.json', stamp = 'node_modules/.package-lock.json';
const stale = !fs.existsSync(stamp) || fs.statSync(lock).mtimeMs > fs.statSync(stamp).mtimeMs + 1000;
if (stale) {
  console.log('[setup] installing npm dependencies (npm ci) ...');
  execSync('npm ci --no-audit --no-fund', { stdio: 'inherit' });
}
