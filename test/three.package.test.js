// The published three.js entry (issue 14): webgl-clustered-lights/three is a subpath export of
// the built package with its own types; three.js is an optional peer dependency that only this
// entry imports; and a TypeScript consumer (test/three-consumer/consumer.ts) type-checks against
// the published types, its @ts-expect-error lines included (each must be an error).
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';

const ROOT = fileURLToPath(new URL('..', import.meta.url));
const pkg = JSON.parse(fs.readFileSync(path.join(ROOT, 'package.json'), 'utf8'));
const built = (/** @type {string} */ f) => {
  const p = path.join(ROOT, f);
  if (!fs.existsSync(p)) throw new Error(`${f} is missing: run \`npm run build\` first (npm test does)`);
  return p;
};

/** Every bare import of a built module and of the modules it imports, relative ones followed. @param {string} file */
function packagesImported(file, seen = new Set()) {
  if (seen.has(file)) return new Set();
  seen.add(file);
  const out = new Set();
  const code = fs.readFileSync(file, 'utf8');
  for (const m of code.matchAll(/^\s*(?:import|export)\s[^'"]*?from\s*["']([^"']+)["']/gm)) {
    if (m[1].startsWith('.')) for (const p of packagesImported(path.resolve(path.dirname(file), m[1]), seen)) out.add(p);
    else out.add(m[1]);
  }
  return out;
}

describe('the webgl-clustered-lights/three entry', () => {
  it('is exported with its types, and three.js is an optional peer dependency pinned to the benchmark\'s version', () => {
    const e = pkg.exports['./three'];
    expect(e).toEqual({ types: './dist/types/src/three/index.d.ts', import: './dist/three.js' });
    built(e.types); built(e.import);
    expect(pkg.peerDependencies.three).toBe('>=0.187.0 <0.188.0');
    expect(pkg.peerDependenciesMeta.three).toEqual({ optional: true });
    expect(pkg.devDependencies.three).toBe('0.187.0'); // exact: the version bench/pages/three.js measures
    expect(pkg.devDependencies['@types/three']).toBe('0.187.0');
    expect(pkg.dependencies.three).toBeUndefined();
  });

  it('only the three entry imports three; the main and reference entries do not', () => {
    expect([...packagesImported(built('dist/three.js'))].sort()).toEqual(['gl-matrix', 'three', 'twgl.js']);
    for (const f of ['dist/webgl-clustered-lights.js', 'dist/reference.js']) expect([...packagesImported(built(f))]).not.toContain('three');
  });

  it('a TypeScript consumer type-checks against the published types (and its deliberate mistakes do not)', () => {
    built('dist/types/src/three/index.d.ts');
    const tsc = path.join(ROOT, 'node_modules/typescript/bin/tsc');
    let out = '';
    try {
      out = execFileSync(process.execPath, [tsc, '-p', 'test/three-consumer/tsconfig.json'], { cwd: ROOT, encoding: 'utf8' });
    } catch (e) {
      out = String(/** @type {any} */ (e).stdout || e);
    }
    expect(out).toBe('');
    const expected = fs.readFileSync(path.join(ROOT, 'test/three-consumer/consumer.ts'), 'utf8').match(/@ts-expect-error/g) || [];
    expect(expected.length).toBeGreaterThanOrEqual(6);
  }, 60_000);
});
