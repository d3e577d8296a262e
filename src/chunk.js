// The forward-shading GLSL chunk an application pastes into its fragment shader, the textures it
// samples (named once, here), and the two ways to bind them: twgl.setUniforms(programInfo,
// cl.uniforms), or bindUniforms() for raw WebGL2.

import { ShaderError } from '../gl/errors.js';
import { preprocess } from '../gl/preprocess.js';
import { applyFrame, frameLocations } from '../passes/frame.js';

/**
 * The chunk's sampler uniforms, in the order bindUniforms() assigns units, and which texture
 * each one samples: the light source's, or the pipeline's (passes/pipeline.js getters).
 * clTiles and clDepth exist only with depth-aware culling.
 */
const TEXTURES = Object.freeze({
  clLights: 'lights', clRecords: 'records', clTileMask: 'tileMask', clSliceMask: 'sliceMask',
  clTileOcc: 'tileOcc', clSliceOcc: 'sliceOcc', clTiles: 'tiles', clDepth: 'sceneDepth',
});
/** The samplers that exist only with depth-aware culling. */
const DEPTH_TEXTURES = new Set(['clTiles', 'clDepth']);
/** The one array texture among them (glsl/records.glsl); the others are 2D. */
const ARRAY_TEXTURES = new Set(['clRecords']);

/**
 * The chunk's textures of one frame, by sampler name (clTiles and clDepth only with depth culling).
 * @typedef {{clLights: WebGLTexture, clRecords: WebGLTexture, clTileMask: WebGLTexture, clSliceMask: WebGLTexture,
 *            clTileOcc: WebGLTexture, clSliceOcc: WebGLTexture, clTiles?: WebGLTexture, clDepth?: WebGLTexture}} ChunkTextures
 */

/**
 * Names of the chunk's sampler uniforms for a configuration.
 * @param {boolean} depthCulling
 * @returns {string[]}
 */
export function chunkTextures(depthCulling) {
  return Object.keys(TEXTURES).filter((n) => depthCulling || !DEPTH_TEXTURES.has(n));
}

/**
 * This frame's texture for each sampler name.
 * @param {string[]} names @param {Record<string, any>} pipe the pipeline @param {WebGLTexture} lights
 * @returns {ChunkTextures}
 */
export function chunkTextureValues(names, pipe, lights) {
  /** @type {Record<string, WebGLTexture>} */ const out = {};
  for (const n of names) {
    const from = TEXTURES[/** @type {keyof typeof TEXTURES} */ (n)];
    out[n] = from === 'lights' ? lights : pipe[from];
  }
  return /** @type {ChunkTextures} */ (out);
}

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
 * @param {string[]} textures the sampler uniforms, in unit order
 */
export function bindChunkUniforms(gl, program, values, cache, firstUnit, textures) {
  let locs = cache.get(program);
  if (!locs) {
    locs = frameLocations(gl, program, textures);
    cache.set(program, locs);
  }
  let unit = firstUnit;
  for (const n of textures) {
    gl.activeTexture(gl.TEXTURE0 + unit);
    gl.bindTexture(ARRAY_TEXTURES.has(n) ? gl.TEXTURE_2D_ARRAY : gl.TEXTURE_2D, values[n]);
    gl.uniform1i(locs[n], unit);
    unit++;
  }
  applyFrame(gl, locs, /** @type {any} */ (values));
  return unit;
}

/** The GLSL an application's own sources may #include (the rest is the chunk's inside). */
const PUBLIC_INCLUDES = Object.freeze(['clustered']);

/**
 * An application's program sources, named `${name}.vert` and `${name}.frag`, after checking that
 * they #include only the chunk: another name throws a ShaderError that names it, its line, and
 * what may be included (the chunk's internal file names are not part of the API).
 * @param {string} name @param {string} vertexSource @param {string} fragmentSource
 * @returns {Record<string, string>}
 */
export function checkIncludes(name, vertexSource, fragmentSource) {
  const own = { [`${name}.vert`]: vertexSource, [`${name}.frag`]: fragmentSource };
  for (const [file, text] of Object.entries(own)) {
    text.split('\n').forEach((line, i) => {
      const m = /^\s*#include\s+"([^"]*)"\s*$/.exec(line);
      if (!m || PUBLIC_INCLUDES.includes(m[1])) return;
      const allowed = PUBLIC_INCLUDES.map((n) => `"${n}"`).join(', ');
      throw new ShaderError(`${name}: #include "${m[1]}" in ${file}:${i + 1} is not a source of this library; what you can include: ${allowed} (the forward chunk)`,
        { pass: name, file, log: `unknown #include "${m[1]}"`, source: `>>${String(i + 1).padStart(5)} ${file}:${i + 1} | ${line}` });
    });
  }
  return own;
}
