#!/usr/bin/env node
// `node bench/rewrite.mjs [DIR]`: recompute the summary (ratios, sweeps, targets) of an existing
// latest.json and rewrite latest.md and both plots from it, without measuring anything again.
import { execSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { validateResults } from './record.mjs';
import { markdown, summarize } from './report.mjs';
import { timeVsError, timeVsLights } from './svg.mjs';
import { ROOT } from './serve.mjs';

const dir = path.resolve(process.argv[2] || path.join(ROOT, 'bench/results'));
const file = path.join(dir, 'latest.json');
const r = JSON.parse(fs.readFileSync(file, 'utf8'));
r.summary = summarize(r);
// Say so in the file: the cases are the run's, the summary is this code's.
let head = 'unknown (not a git checkout)';
try { head = execSync('git rev-parse HEAD', { cwd: ROOT, encoding: 'utf8' }).trim(); } catch { /* keep the placeholder */ }
r.summaryRewritten = { by: 'node bench/rewrite.mjs', commit: head, date: new Date().toISOString() };
const bad = validateResults(r);
if (bad.length) console.log(`schema problems: ${bad.join('; ')}`);
fs.writeFileSync(file, JSON.stringify(r, null, 1) + '\n');
fs.writeFileSync(path.join(dir, 'latest.md'), markdown(r));
fs.writeFileSync(path.join(dir, 'time-vs-error.svg'), timeVsError(r));
fs.writeFileSync(path.join(dir, 'time-vs-lights.svg'), timeVsLights(r));
console.log(`rewrote ${path.relative(process.cwd(), dir) || '.'}: latest.json summary, latest.md, time-vs-error.svg, time-vs-lights.svg`);
