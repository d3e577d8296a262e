// Where the passes read a frame's lights from: the CPU light store (uploads only what changed),
// or lights that live on the GPU, as the application's texture in the store layout or its buffer
// copied GPU-side into the store every frame. Either way no CPU work per light.

import * as check from './check.js';
import { copyBufferToTexture } from '../gl/copy.js';
import { LIGHT_FLOATS, LIGHT_TEXELS, LIGHTS_PER_ROW } from '../passes/layout.js';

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
  const bytesPerLight = LIGHT_FLOATS * 4;
  if (s.buffer) {
    if (!(s.buffer instanceof WebGLBuffer)) throw new TypeError(`useGpuLights buffer=${check.show(s.buffer)}, must be a WebGLBuffer`);
    const bound = gl.getParameter(gl.COPY_READ_BUFFER_BINDING);
    gl.bindBuffer(gl.COPY_READ_BUFFER, s.buffer);
    const bytes = gl.getBufferParameter(gl.COPY_READ_BUFFER, gl.BUFFER_SIZE);
    gl.bindBuffer(gl.COPY_READ_BUFFER, bound);
    if (bytes < count * bytesPerLight) {
      throw new RangeError(`useGpuLights count=${count} needs a buffer of ${count * bytesPerLight} bytes (${bytesPerLight} per light), ` +
        `this one has ${bytes} (${Math.floor(bytes / bytesPerLight)} lights)`);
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
  if (full) copyBufferToTexture(gl, buffer, store, LIGHT_TEXELS * LIGHTS_PER_ROW, full, gl.RGBA, gl.FLOAT);
  if (rest) copyBufferToTexture(gl, buffer, store, LIGHT_TEXELS * rest, 1, gl.RGBA, gl.FLOAT, 0, full, full * LIGHTS_PER_ROW * LIGHT_FLOATS * 4);
}

/**
 * The light source of a clustered lighting: its CPU store, or the GPU lights handed over.
 * @param {WebGL2RenderingContext} gl @param {ReturnType<typeof import('./lightStore.js').createLightStore>} store
 * @param {number} maxLights
 */
export function createLightSource(gl, store, maxLights) {
  /** @type {GpuLights | null} */ let gpu = null;
  return {
    /** The lights handed over by useGpuLights(), or null: the CPU store. */
    get gpu() { return gpu; },
    /** Lights 0..count-1 are shaded. */
    get count() { return gpu ? gpu.count : store.count; },
    /** The store's slot -> index order (lightStore.js), or null where slot = index (GPU lights: always). */
    get order() { return gpu ? null : store.order; },
    /** Might any light be a spot? (Unknown for GPU lights: yes.) */
    get spots() { return gpu ? true : store.hasSpots(); },
    /** Could the lights differ from the last frame's? GPU lights may move without our knowing. */
    get changed() { return !!gpu || store.dirty; },
    /** @param {unknown} src a useGpuLights() argument, or null for the CPU store */
    use(src) {
      if (src === null) { gpu = null; store.markAll(); return; }
      gpu = checkGpuLights(gl, src, maxLights);
    },
    /** The context was lost: the application's GPU lights died with it. */
    forget() { gpu = null; },
    upload() {
      if (!gpu) store.upload();
      else if (gpu.buffer) copyGpuLights(gl, gpu.buffer, gpu.count, /** @type {WebGLTexture} */ (store.texture));
    },
    texture() { return /** @type {WebGLTexture} */ (gpu && gpu.texture ? gpu.texture : store.texture); },
  };
}
