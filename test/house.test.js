// The house rules (README "Repository"), checked at grep level on every file:
//   1. Imports run one way, down the floors: src/ (facade, CPU side) -> passes/ (the GPU frame)
//      -> gl/ (GL helpers) and glsl/ (sources). gl/ and glsl/ import nothing outside their own
//      folder, passes/ imports no package, and the two entries (src/index.js,
//      src/reference/index.js) only re-export.
//   2. Applications (scenes/, playground/, bench/, examples/, the engine page) reach the library
//      only through its published names, as a user's app would.
//   3. A layout fact is never spelled out as a literal where passes/layout.js (and its CL_*
//      defines, glsl/records.glsl) defines it.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';

const ROOT = fileURLToPath(new URL('..', import.meta.url));
const FLOORS = { gl: 0, glsl: 0, passes: 1, src: 2 };
const LIBRARY = Object.keys(FLOORS);
const APPS = ['scenes', 'playground', 'bench', 'examples', 'test/engines/page'];

/** Every file below `dir` (relative to the root) with one of `exts`. @param {string} dir @param {string[]} exts */
function files(dir, exts) {
  /** @type {string[]} */ const out = [];
  const walk = (/** @type {string} */ d) => {
    for (const e of fs.readdirSync(path.join(ROOT, d), { withFileTypes: true })) {
      const p = path.join(d, e.name);
      if (e.isDirectory()) { if (!['node_modules', 'results'].includes(e.name)) walk(p); } else if (exts.some((x) => e.name.endsWith(x))) out.push(p);
    }
  };
  if (fs.existsSync(path.join(ROOT, dir))) walk(dir);
  return out;
}

/** Runtime imports and re-exports of a JS file (JSDoc `import('...')` types are not imports). @param {string} text */
function importsOf(text) {
  const code = text.replace(/\/\*[\s\S]*?\*\//g, '').replace(/(^|[^:])\/\/.*$/gm, '$1');
  return [...code.matchAll(/^\s*(?:import|export)\s[^'"]*?from\s*['"]([^'"]+)['"]|^\s*import\s*['"]([^'"]+)['"]/gm)].map((m) => m[1] || m[2]);
}

/** The top folder of the library a path lies in, or null. @param {string} rel */
const floorOf = (rel) => LIBRARY.find((f) => rel === f || rel.startsWith(`${f}/`)) ?? null;

describe('one-way house', () => {
  it('every import of the library runs down the floors (src -> passes -> gl, glsl)', () => {
    /** @type {string[]} */ const bad = [];
    let checked = 0;
    for (const f of LIBRARY.flatMap((d) => files(d, ['.js']))) {
      const from = /** @type {keyof typeof FLOORS} */ (floorOf(f));
      for (const spec of importsOf(fs.readFileSync(path.join(ROOT, f), 'utf8'))) {
        checked++;
        if (!spec.startsWith('.')) {
          if (from !== 'src') bad.push(`${f}: imports the package "${spec}" (only src/ may use packages)`);
          continue;
        }
        const target = path.relative(ROOT, path.resolve(path.dirname(path.join(ROOT, f)), spec.replace(/\?raw$/, '')));
        const to = floorOf(target);
        if (!to) { bad.push(`${f}: imports ${target}, outside the library`); continue; }
        if ((from === 'gl' || from === 'glsl') && to !== from) bad.push(`${f}: imports ${target}; ${from}/ imports nothing outside ${from}/`);
        else if (FLOORS[to] > FLOORS[from]) bad.push(`${f}: imports ${target}, an upward import (${from}/ is below ${to}/)`);
      }
    }
    expect(checked).toBeGreaterThan(100);
    expect(bad).toEqual([]);
  });

  it('the entries only re-export', () => {
    for (const f of ['src/index.js', 'src/reference/index.js']) {
      const code = fs.readFileSync(path.join(ROOT, f), 'utf8').replace(/\/\/.*$/gm, '').trim();
      const statements = code.split(/;\s*/).filter(Boolean);
      expect(statements.length).toBeGreaterThan(2);
      for (const s of statements) expect(s, f).toMatch(/^export\s*(?:\{[^}]*\}|\*)\s*from\s*'[^']+'$/s);
    }
  });

  it('applications use the library through its published names only', () => {
    /** @type {string[]} */ const bad = [];
    for (const f of APPS.flatMap((d) => files(d, ['.js', '.mjs']))) {
      for (const spec of importsOf(fs.readFileSync(path.join(ROOT, f), 'utf8'))) {
        if (!spec.startsWith('.')) continue;
        const target = path.relative(ROOT, path.resolve(path.dirname(path.join(ROOT, f)), spec));
        if (floorOf(target)) bad.push(`${f}: imports ${target}; use 'webgl-clustered-lights' or 'webgl-clustered-lights/reference'`);
      }
    }
    expect(bad).toEqual([]);
  });
});

/**
 * Layout facts as literals, and where each is defined. Each pattern is what a re-derivation of
 * the fact looks like; the definitions themselves are exempt.
 */
const LITERALS = [
  { re: /\b[35]\s*\*\s*(?:CL_)?(?:LIGHTS|BOUNDS)_PER_ROW|(?:LIGHTS|BOUNDS)_PER_ROW\)?\s*\*\s*[35]u?\b/, use: 'LIGHT_TEXELS / BOUNDS_TEXELS (CL_LIGHT_TEXELS / CL_BOUNDS_TEXELS)' },
  { re: /\b(?:i|k|n|o|idx|index)\s*\*\s*(?:12|20)\b/, use: 'LIGHT_FLOATS / BOUNDS_FLOATS' },
  { re: /\(\s*\w*[cC]apacity\s*\+\s*2\s*\)\s*\/\s*8/, use: 'recordTexels(capacity)' },
  { re: /\/\s*4\s*\)\s*\*\s*8\s*-\s*2/, use: 'maxCapacity(tfComponents)' },
  { re: /1\s*\+\s*\(\s*\w+\s*>>\s*1\s*\)|16\s*\*\s*\(\s*\w+\s*&\s*1\s*\)/, use: 'the record helpers (readRecordIndex / writeRecordIndex, glsl/records.glsl)' },
  { re: /[<>]=?\s*-1\.5\b/, use: 'SPOT_TEST (clIsSpot in GLSL)' },
  { re: /clBoundsTexel\(\s*\w+\s*,\s*\d\s*\)/, use: 'the CL_BOUNDS_<NAME> texel defines' },
];
const DEFINITIONS = new Set(['passes/layout.js', 'glsl/records.glsl']);

describe('every layout fact defined once', () => {
  it('no layout constant is spelled out as a literal where passes/layout.js defines it', () => {
    /** @type {string[]} */ const bad = [];
    const all = [...LIBRARY, ...APPS].flatMap((d) => files(d, ['.js', '.mjs', '.glsl', '.vert', '.frag']));
    for (const f of all) {
      if (DEFINITIONS.has(f)) continue;
      fs.readFileSync(path.join(ROOT, f), 'utf8').split('\n').forEach((line, n) => {
        const code = line.replace(/\/\/.*$/, '');
        for (const { re, use } of LITERALS) if (re.test(code)) bad.push(`${f}:${n + 1}: ${line.trim()}  -> use ${use}`);
      });
    }
    expect(all.length).toBeGreaterThan(100);
    expect(bad).toEqual([]);
  });
});
