// Compile and link with errors that name the pass, the file and the failing line, and show the
// numbered source there (twgl / regl practice). Programs are created through the tracker.

import { ShaderError } from './errors.js';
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
 * A program whose compile and link have been issued but not checked: with
 * KHR_parallel_shader_compile the driver finishes them in the background.
 * @typedef {object} PendingProgram
 * @property {WebGLProgram} program
 * @property {WebGLShader} vs
 * @property {WebGLShader} fs
 * @property {import('./preprocess.js').Preprocessed} vp
 * @property {import('./preprocess.js').Preprocessed} fp
 * @property {ProgramSpec} spec
 */

/**
 * Issue compile and link without asking for any status (no wait).
 * @param {WebGL2RenderingContext} gl @param {import('./tracker.js').Tracker} tracker @param {ProgramSpec} spec
 * @returns {PendingProgram}
 */
export function startProgram(gl, tracker, spec) {
  const defines = spec.defines || {};
  const vp = preprocess(spec.vert, { ...spec.sources }, defines);
  const fp = preprocess(spec.frag, { ...spec.sources }, defines);
  /** @param {number} type @param {import('./preprocess.js').Preprocessed} pre */
  const shader = (type, pre) => {
    const sh = tracker.shader(type);
    gl.shaderSource(sh, pre.code);
    gl.compileShader(sh);
    return sh;
  };
  const vs = shader(gl.VERTEX_SHADER, vp), fs = shader(gl.FRAGMENT_SHADER, fp);
  const program = tracker.program();
  gl.attachShader(program, vs);
  gl.attachShader(program, fs);
  if (spec.varyings) gl.transformFeedbackVaryings(program, spec.varyings, gl.INTERLEAVED_ATTRIBS);
  gl.linkProgram(program);
  return { program, vs, fs, vp, fp, spec };
}

/**
 * With KHR_parallel_shader_compile: has the driver finished (asking does not wait)? Without it
 * the answer is always yes, and finishProgram() then waits.
 * @param {WebGL2RenderingContext} gl @param {PendingProgram} p @param {any} ext
 */
export function programSettled(gl, p, ext) {
  return !ext || gl.getProgramParameter(p.program, ext.COMPLETION_STATUS_KHR);
}

/**
 * Check a started program. Throws ShaderError naming the pass, the file and the failing line
 * with the numbered source; the shaders are deleted either way.
 * @param {WebGL2RenderingContext} gl @param {import('./tracker.js').Tracker} tracker @param {PendingProgram} p
 * @returns {WebGLProgram}
 */
export function finishProgram(gl, tracker, p) {
  const { program, vs, fs, vp, fp, spec } = p;
  const linked = gl.getProgramParameter(program, gl.LINK_STATUS) || gl.isContextLost();
  /** @type {ShaderError | null} */ let error = null;
  if (!linked) {
    for (const [sh, pre, file, stage] of /** @type {const} */ ([[vs, vp, spec.vert, 'vertex'], [fs, fp, spec.frag, 'fragment']])) {
      if (error || gl.getShaderParameter(sh, gl.COMPILE_STATUS)) continue;
      const log = gl.getShaderInfoLog(sh) || '(no info log)';
      const marks = errorLines(log);
      const first = [...marks][0];
      const at = first && pre.lines[first - 1] ? pre.lines[first - 1] : { file, line: 0 };
      const source = numberedSource(pre, marks);
      error = new ShaderError(`${spec.pass}: ${stage} shader ${file} failed to compile at ${at.file}:${at.line}: ${log.trim().split('\n')[0]}\n${source}`,
        { pass: spec.pass, file: at.file, log, source });
    }
    if (!error) {
      const log = gl.getProgramInfoLog(program) || '(no info log)';
      const source = `--- ${spec.vert}\n${numberedSource(vp, new Set())}\n--- ${spec.frag}\n${numberedSource(fp, new Set())}`;
      error = new ShaderError(`${spec.pass}: program ${spec.vert} + ${spec.frag} failed to link: ${log.trim()}`,
        { pass: spec.pass, file: `${spec.vert} + ${spec.frag}`, log, source });
    }
  }
  // Shaders are not needed once linked; deleting them now keeps the object count honest.
  gl.detachShader(program, vs); gl.detachShader(program, fs);
  tracker.deleteShader(vs); tracker.deleteShader(fs);
  if (error) { tracker.deleteProgram(program); throw error; }
  return program;
}

/**
 * Build a program, waiting for it. Throws ShaderError on a compile or link failure.
 * @param {WebGL2RenderingContext} gl @param {import('./tracker.js').Tracker} tracker @param {ProgramSpec} spec
 * @returns {WebGLProgram}
 */
export function buildProgram(gl, tracker, spec) {
  return finishProgram(gl, tracker, startProgram(gl, tracker, spec));
}
