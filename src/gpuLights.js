// Lights that live on the GPU: checks of what the application hands over, and the per-frame
// GPU-side copy of a buffer into the light store (no CPU work per light).

import * as check from './check.js';
import { LIGHTS_PER_ROW, LIGHT_FLOATS } from './layout.js';
import { copyBufferToTexture } from './gl/uniforms.js';

/** @typedef {{texture: WebGLTexture | null, buffer: WebGLBuffer | null, count: number}} GpuLights */

/**
 * Check a useGpuLights() argument. A buffer must hold `count` lights (its size is asked from
 * GL); a texture gets NEAREST filtering, since texelFetch reads zeros from an incomplete texture.
 * @param {WebGL2RenderingContext} gl @param {unknown} src @param {number} maxLights
 * @returns {GpuLights}
 */
export function checkGpuLights(gl, src, maxLights) {
  /** @type {{texture?: any, buffer?: any, count?: any}} */
  const s = check.options('useGpuLights', src, { texture: undefined, buffer: undefined, count: undefined });
  if (!!s.texture === !!s.buffer) throw new TypeError('useGpuLights: pass exactly one of texture or buffer');
  const count = check.int('useGpuLights count', s.count, 0, maxLights);
  if (s.buffer) {
    if (!(s.buffer instanceof WebGLBuffer)) throw new TypeError(`useGpuLights buffer=${check.show(s.buffer)}, must be a WebGLBuffer`);
    const bound = gl.getParameter(gl.COPY_READ_BUFFER_BINDING);
    gl.bindBuffer(gl.COPY_READ_BUFFER, s.buffer);
    const bytes = gl.getBufferParameter(gl.COPY_READ_BUFFER, gl.BUFFER_SIZE);
    gl.bindBuffer(gl.COPY_READ_BUFFER, bound);
    if (bytes < count * LIGHT_FLOATS * 4) {
      throw new RangeError(`useGpuLights count=${count} needs a buffer of ${count * LIGHT_FLOATS * 4} bytes (48 per light), ` +
        `this one has ${bytes} (${Math.floor(bytes / (LIGHT_FLOATS * 4))} lights)`);
    }
  } else {
    if (!(s.texture instanceof WebGLTexture)) throw new TypeError(`useGpuLights texture=${check.show(s.texture)}, must be a WebGLTexture`);
    const bound = gl.getParameter(gl.TEXTURE_BINDING_2D);
    gl.bindTexture(gl.TEXTURE_2D, s.texture);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    gl.bindTexture(gl.TEXTURE_2D, bound);
  }
  return { texture: s.texture || null, buffer: s.buffer || null, count };
}

/**
 * Copy a light buffer into the store texture: whole rows in one copy, the last partial row in a
 * second, so the buffer needs to hold only `count` lights.
 * @param {WebGL2RenderingContext} gl @param {WebGLBuffer} buffer @param {number} count @param {WebGLTexture} store
 */
export function copyGpuLights(gl, buffer, count, store) {
  const full = Math.floor(count / LIGHTS_PER_ROW), rest = count - full * LIGHTS_PER_ROW;
  if (full) copyBufferToTexture(gl, buffer, store, 3 * LIGHTS_PER_ROW, full, gl.RGBA, gl.FLOAT);
  if (rest) copyBufferToTexture(gl, buffer, store, 3 * rest, 1, gl.RGBA, gl.FLOAT, 0, full, full * LIGHTS_PER_ROW * LIGHT_FLOATS * 4);
}
