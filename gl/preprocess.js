// A tiny GLSL preprocessor: `#include "name"` (each name once per program, unknown names throw)
// and `#define` injection right after `#version`, so that `#version 300 es` stays on line 1.
// It keeps a line map so that a driver's "0:57" can be traced back to the file and line.

/**
 * @typedef {object} Preprocessed
 * @property {string} code final GLSL source
 * @property {{file: string, line: number}[]} lines origin of each output line (index = line - 1)
 */

/**
 * @param {string} file name of the top-level source (a key of `sources`)
 * @param {Record<string, string>} sources all GLSL sources by name
 * @param {Record<string, string | number | boolean>} [defines] injected after #version
 * @returns {Preprocessed}
 */
export function preprocess(file, sources, defines = {}) {
  /** @type {string[]} */ const out = [];
  /** @type {{file: string, line: number}[]} */ const lines = [];
  const seen = new Set();
  /** @param {string} text @param {string} f @param {number} l */
  const emit = (text, f, l) => { out.push(text); lines.push({ file: f, line: l }); };

  /** @param {string} name @param {string} from */
  const include = (name, from) => {
    if (!Object.prototype.hasOwnProperty.call(sources, name)) {
      throw new Error(`#include "${name}" in ${from}: unknown GLSL source, known: ${Object.keys(sources).sort().join(', ')}`);
    }
    if (seen.has(name)) return;
    seen.add(name);
    sources[name].split('\n').forEach((text, i) => {
      const m = /^\s*#include\s+"([^"]+)"\s*$/.exec(text);
      if (m) include(m[1], `${name}:${i + 1}`);
      else if (/^\s*#version\b/.test(text)) {
        if (out.length !== 0) throw new Error(`#version in ${name}:${i + 1} must be the first line of the program`);
        emit(text, name, i + 1);
        for (const [k, v] of Object.entries(defines)) {
          if (!/^[A-Za-z_][A-Za-z0-9_]*$/.test(k)) throw new Error(`define name "${k}" is not a GLSL identifier`);
          emit(`#define ${k} ${typeof v === 'boolean' ? (v ? 1 : 0) : v}`, '<defines>', 0);
        }
      } else emit(text, name, i + 1);
    });
  };
  include(file, '<top>');
  return { code: out.join('\n'), lines };
}

/**
 * Source with line numbers; lines named in `marks` get a ">>" marker. Shows `context` lines
 * around each mark (all lines when there is no mark).
 * @param {Preprocessed} p @param {Set<number>} marks 1-based output line numbers
 * @param {number} [context]
 */
export function numberedSource(p, marks, context = 6) {
  const src = p.code.split('\n');
  /** @param {number} n */
  const keep = (n) => marks.size === 0 || [...marks].some((m) => Math.abs(m - n) <= context);
  /** @type {string[]} */ const rows = [];
  let gap = false;
  src.forEach((text, i) => {
    const n = i + 1;
    if (!keep(n)) { gap = true; return; }
    if (gap && rows.length) rows.push('   ...');
    gap = false;
    const o = p.lines[i];
    rows.push(`${marks.has(n) ? '>>' : '  '}${String(n).padStart(5)} ${o.file}:${o.line}`.padEnd(34) + `| ${text}`);
  });
  return rows.join('\n');
}

/**
 * Line numbers named in a driver's info log. ANGLE: "ERROR: 0:57: ...", Mesa: "0:57(12): error: ...".
 * @param {string} log
 * @returns {Set<number>}
 */
export function errorLines(log) {
  const set = new Set();
  for (const m of log.matchAll(/(?:^|\s)\d+:(\d+)(?:\(\d+\))?\s*:/gm)) set.add(Number(m[1]));
  return set;
}
