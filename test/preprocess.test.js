import { describe, expect, test } from 'vitest';
import { errorLines, numberedSource, preprocess } from '../gl/preprocess.js';

const sources = {
  'a.vert': '#version 300 es\n#include "lib"\nvoid main() {\n  gl_Position = f();\n}',
  lib: '#include "base"\nvec4 f() { return g(); }',
  base: 'vec4 g() { return vec4(0.0); }\n',
  'cycle.vert': '#version 300 es\n#include "lib"\n#include "base"\n',
  'bad.vert': '#version 300 es\n#include "nope"\n',
  'late.vert': '// comment\n#version 300 es\n',
};

describe('GLSL preprocessor', () => {
  test('includes once, defines after #version on line 1, line map back to files', () => {
    const p = preprocess('a.vert', sources, { CL_X: 3, CL_ON: true });
    const lines = p.code.split('\n');
    expect(lines[0]).toBe('#version 300 es');
    expect(lines[1]).toBe('#define CL_X 3');
    expect(lines[2]).toBe('#define CL_ON 1');
    expect(p.code.match(/vec4 g\(\)/g)).toHaveLength(1);
    const at = lines.indexOf('vec4 f() { return g(); }');
    expect(p.lines[at]).toEqual({ file: 'lib', line: 2 });
    expect(p.lines[lines.indexOf('  gl_Position = f();')]).toEqual({ file: 'a.vert', line: 4 });
    expect(preprocess('cycle.vert', sources).code.match(/vec4 g\(\)/g)).toHaveLength(1);
  });
  test('unknown include and misplaced #version throw with the place', () => {
    expect(() => preprocess('bad.vert', sources)).toThrow(/#include "nope" in bad.vert:2: unknown GLSL source/);
    expect(() => preprocess('late.vert', sources)).toThrow(/#version in late.vert:2 must be the first line/);
    expect(() => preprocess('a.vert', sources, { 'bad-name': 1 })).toThrow(/not a GLSL identifier/);
  });
  test('driver logs: ANGLE and Mesa line formats; numbered source marks the line', () => {
    expect([...errorLines("ERROR: 0:57: 'foo' : undeclared identifier\nERROR: 0:60: x")]).toEqual([57, 60]);
    expect([...errorLines("0:12(5): error: `foo' undeclared")]).toEqual([12]);
    const p = preprocess('a.vert', sources);
    const text = numberedSource(p, new Set([4]), 1);
    expect(text).toMatch(/>>\s+4 lib:2\s+\| vec4 f\(\)/);
    expect(text.split('\n')).toHaveLength(3);
  });
});
