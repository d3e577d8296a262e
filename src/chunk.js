// The forward-shading GLSL chunk an application pastes into its fragment shader, and the two
// ways to bind what it reads: twgl.setUniforms(programInfo, cl.uniforms), or bindUniforms() for
// raw WebGL2.

import { preprocess } from './gl/preprocess.js';
import { FRAME_UNIFORMS, applyFrame } from './gl/uniforms.js';

/** Texture uniforms of the chunk, in the order bindUniforms() assigns units. */
export const CHUNK_TEXTURES = ['clLights', 'clRecords', 'clTileMask', 'clSliceMask', 'clTileOcc', 'clSliceOcc'];

/**
 * @param {Record<string, string>} sources @param {Record<string, string | number | boolean>} defines
 */
export function chunkSource(sources, defines) {
  const head = Object.entries(defines).map(([k, v]) => `#define ${k} ${typeof v === 'boolean' ? (v ? 1 : 0) : v}`);
  return `// webgl-clustered-lights forward chunk\n${head.join('\n')}\n${preprocess('clustered', { ...sources }).code}\n`;
}

/**
 * Bind the chunk's textures to units firstUnit.. and set its uniforms on `program` (which must
 * be in use). Returns the next free texture unit.
 * @param {WebGL2RenderingContext} gl @param {WebGLProgram} program @param {Record<string, any>} values
 * @param {WeakMap<WebGLProgram, Record<string, WebGLUniformLocation | null>>} cache @param {number} firstUnit
 * @param {string[]} [textures] the sampler uniforms, in unit order
 */
export function bindChunkUniforms(gl, program, values, cache, firstUnit, textures = CHUNK_TEXTURES) {
  let locs = cache.get(program);
  if (!locs) {
    locs = {};
    for (const n of [...Object.keys(FRAME_UNIFORMS), ...textures]) locs[n] = gl.getUniformLocation(program, n);
    cache.set(program, locs);
  }
  let unit = firstUnit;
  for (const n of textures) {
    gl.activeTexture(gl.TEXTURE0 + unit);
    gl.bindTexture(gl.TEXTURE_2D, values[n]);
    gl.uniform1i(locs[n], unit);
    unit++;
  }
  applyFrame(gl, locs, /** @type {any} */ (values));
  return unit;
}
