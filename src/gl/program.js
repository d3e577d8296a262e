// Compile and link with errors that name the pass, the file and the failing line, and show the
// numbered source there (twgl / regl practice). Programs are created through the tracker.

import { ShaderError } from '../errors.js';
import { errorLines, numberedSource, preprocess } from './preprocess.js';

/**
 * @typedef {object} ProgramSpec
 * @property {string} pass pass name, for messages
 * @property {string} vert top-level vertex source name
 * @property {string} frag top-level fragment source name
 * @property {Record<string, string | number | boolean>} [defines]
 * @property {string[]} [varyings] transform feedback varyings (INTERLEAVED_ATTRIBS)
 * @property {Record<string, string>} sources all GLSL by name
 */

/**
 * @param {WebGL2RenderingContext} gl @param {import('./tracker.js').Tracker} res
 * @param {number} type @param {import('./preprocess.js').Preprocessed} pre @param {string} pass @param {string} file
 */
function compile(gl, res, type, pre, pass, file) {
  const sh = res.shader(type);
  gl.shaderSource(sh, pre.code);
  gl.compileShader(sh);
  if (!gl.getShaderParameter(sh, gl.COMPILE_STATUS) && !gl.isContextLost()) {
    const log = gl.getShaderInfoLog(sh) || '(no info log)';
    res.deleteShader(sh);
    const marks = errorLines(log);
    const first = [...marks][0];
    const at = first && pre.lines[first - 1] ? pre.lines[first - 1] : { file, line: 0 };
    const stage = type === gl.VERTEX_SHADER ? 'vertex' : 'fragment';
    const source = numberedSource(pre, marks);
    throw new ShaderError(
      `${pass}: ${stage} shader ${file} failed to compile at ${at.file}:${at.line}: ${log.trim().split('\n')[0]}\n${source}`,
      { pass, file: at.file, log, source });
  }
  return sh;
}

/**
 * Build a program. Throws ShaderError on a compile or link failure.
 * @param {WebGL2RenderingContext} gl @param {import('./tracker.js').Tracker} res @param {ProgramSpec} spec
 * @returns {WebGLProgram}
 */
export function buildProgram(gl, res, spec) {
  const defines = spec.defines || {};
  const vp = preprocess(spec.vert, { ...spec.sources }, defines);
  const fp = preprocess(spec.frag, { ...spec.sources }, defines);
  const vs = compile(gl, res, gl.VERTEX_SHADER, vp, spec.pass, spec.vert);
  const fs = compile(gl, res, gl.FRAGMENT_SHADER, fp, spec.pass, spec.frag);
  const prog = res.program();
  gl.attachShader(prog, vs);
  gl.attachShader(prog, fs);
  if (spec.varyings) gl.transformFeedbackVaryings(prog, spec.varyings, gl.INTERLEAVED_ATTRIBS);
  gl.linkProgram(prog);
  // Shaders are not needed once linked; deleting them now keeps the object count honest.
  gl.detachShader(prog, vs); gl.detachShader(prog, fs);
  res.deleteShader(vs); res.deleteShader(fs);
  if (!gl.getProgramParameter(prog, gl.LINK_STATUS) && !gl.isContextLost()) {
    const log = gl.getProgramInfoLog(prog) || '(no info log)';
    res.deleteProgram(prog);
    const source = `--- ${spec.vert}\n${numberedSource(vp, new Set())}\n--- ${spec.frag}\n${numberedSource(fp, new Set())}`;
    throw new ShaderError(`${spec.pass}: program ${spec.vert} + ${spec.frag} failed to link: ${log.trim()}`,
      { pass: spec.pass, file: `${spec.vert} + ${spec.frag}`, log, source });
  }
  return prog;
}

/**
 * Uniform locations by name (missing ones, optimised away by the driver, map to null).
 * @param {WebGL2RenderingContext} gl @param {WebGLProgram} prog @param {string[]} names
 * @returns {Record<string, WebGLUniformLocation | null>}
 */
export function uniformLocations(gl, prog, names) {
  /** @type {Record<string, WebGLUniformLocation | null>} */ const out = {};
  for (const n of names) out[n] = gl.getUniformLocation(prog, n);
  return out;
}
