// Asynchronous readback for debugging and statistics: a GPU-side copy of the buffer into a
// scratch buffer, a fence, polling without blocking, then getBufferSubData once the fence has
// signalled. Never called from update(); never stalls the frame.

import { StateError } from '../gl/errors.js';
import { BOUNDS_FLOATS, BOUNDS_RECORD, convertRecords, readRecordIndex, readRecordParts } from './layout.js';

/**
 * @param {WebGL2RenderingContext} gl @param {import('../gl/tracker.js').Tracker} tracker
 * @param {WebGLBuffer} source @param {number} bytes
 * @returns {Promise<Uint32Array>}
 */
export async function readBufferAsync(gl, tracker, source, bytes) {
  const copyRead = gl.getParameter(gl.COPY_READ_BUFFER_BINDING), copyWrite = gl.getParameter(gl.COPY_WRITE_BUFFER_BINDING);
  const scratch = tracker.buffer();
  gl.bindBuffer(gl.COPY_READ_BUFFER, source);
  gl.bindBuffer(gl.COPY_WRITE_BUFFER, scratch);
  gl.bufferData(gl.COPY_WRITE_BUFFER, bytes, gl.STREAM_READ);
  gl.copyBufferSubData(gl.COPY_READ_BUFFER, gl.COPY_WRITE_BUFFER, 0, 0, bytes);
  gl.bindBuffer(gl.COPY_READ_BUFFER, copyRead);
  gl.bindBuffer(gl.COPY_WRITE_BUFFER, copyWrite);
  const sync = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
  gl.flush();
  try {
    for (;;) {
      if (gl.isContextLost() || !sync) throw new StateError('readback: the WebGL context was lost before the data arrived');
      const r = gl.clientWaitSync(sync, 0, 0);
      if (r === gl.WAIT_FAILED) throw new StateError('readback: clientWaitSync failed');
      if (r === gl.ALREADY_SIGNALED || r === gl.CONDITION_SATISFIED) break;
      await new Promise((done) => setTimeout(done, 2));
    }
    const out = new Uint32Array(bytes / 4);
    const cr = gl.getParameter(gl.COPY_READ_BUFFER_BINDING);
    gl.bindBuffer(gl.COPY_READ_BUFFER, scratch);
    gl.getBufferSubData(gl.COPY_READ_BUFFER, 0, out);
    gl.bindBuffer(gl.COPY_READ_BUFFER, cr);
    return out;
  } finally {
    if (sync) gl.deleteSync(sync);
    tracker.release(scratch);
  }
}

/**
 * Read an RGBA32UI render target, asynchronously: readPixels into a pixel-pack buffer (queued,
 * no wait), a fence, then getBufferSubData once it has signalled.
 * @param {WebGL2RenderingContext} gl @param {import('../gl/tracker.js').Tracker} tracker
 * @param {WebGLFramebuffer} fb @param {number} w @param {number} h
 * @returns {Promise<Uint32Array>}
 */
export async function readTargetAsync(gl, tracker, fb, w, h) {
  const readFb = gl.getParameter(gl.READ_FRAMEBUFFER_BINDING), pack = gl.getParameter(gl.PIXEL_PACK_BUFFER_BINDING);
  const pbo = tracker.buffer();
  gl.bindBuffer(gl.PIXEL_PACK_BUFFER, pbo);
  gl.bufferData(gl.PIXEL_PACK_BUFFER, w * h * 16, gl.STREAM_READ);
  gl.bindFramebuffer(gl.READ_FRAMEBUFFER, fb);
  const rowLength = gl.getParameter(gl.PACK_ROW_LENGTH); // (debug path: this query may wait)
  gl.pixelStorei(gl.PACK_ROW_LENGTH, 0);
  gl.readPixels(0, 0, w, h, gl.RGBA_INTEGER, gl.UNSIGNED_INT, 0);
  gl.pixelStorei(gl.PACK_ROW_LENGTH, rowLength);
  gl.bindFramebuffer(gl.READ_FRAMEBUFFER, readFb);
  gl.bindBuffer(gl.PIXEL_PACK_BUFFER, pack);
  try {
    return await readBufferAsync(gl, tracker, pbo, w * h * 16);
  } finally {
    tracker.release(pbo);
  }
}

/**
 * Read the records (every layer of the RGBA32UI array texture) asynchronously, in cluster order
 * (passes/layout.js convertRecords).
 * @param {WebGL2RenderingContext} gl @param {import('../gl/tracker.js').Tracker} tracker
 * @param {WebGLTexture} records @param {import('./layout.js').Layout} layout
 * @returns {Promise<Uint32Array>}
 */
export async function readRecordsAsync(gl, tracker, records, layout) {
  const W = layout.recordWidth, H = layout.recordHeight, layerBytes = W * H * 16;
  const readFb = gl.getParameter(gl.READ_FRAMEBUFFER_BINDING), pack = gl.getParameter(gl.PIXEL_PACK_BUFFER_BINDING);
  const pbo = tracker.buffer(), fb = tracker.framebuffer();
  gl.bindBuffer(gl.PIXEL_PACK_BUFFER, pbo);
  gl.bufferData(gl.PIXEL_PACK_BUFFER, layerBytes * layout.recordLayers, gl.STREAM_READ);
  gl.bindFramebuffer(gl.READ_FRAMEBUFFER, fb);
  const rowLength = gl.getParameter(gl.PACK_ROW_LENGTH); // (debug path: this query may wait)
  gl.pixelStorei(gl.PACK_ROW_LENGTH, 0);
  for (let k = 0; k < layout.recordLayers; k++) {
    gl.framebufferTextureLayer(gl.READ_FRAMEBUFFER, gl.COLOR_ATTACHMENT0, records, 0, k);
    gl.readPixels(0, 0, W, H, gl.RGBA_INTEGER, gl.UNSIGNED_INT, k * layerBytes);
  }
  gl.pixelStorei(gl.PACK_ROW_LENGTH, rowLength);
  gl.bindFramebuffer(gl.READ_FRAMEBUFFER, readFb);
  gl.bindBuffer(gl.PIXEL_PACK_BUFFER, pack);
  tracker.release(fb);
  try {
    return convertRecords(layout, await readBufferAsync(gl, tracker, pbo, layerBytes * layout.recordLayers), false);
  } finally {
    tracker.release(pbo);
  }
}

/**
 * Decode the tile texture of depth-aware culling (glsl/tiles.glsl) into grid.js TileClusters.
 * @param {Uint32Array} words @param {number} tiles
 * @returns {{lo: number, hi: number, s0: number, s1: number, m: number, n: number}[]}
 */
export function decodeTiles(words, tiles) {
  const f = new Float32Array(words.buffer, words.byteOffset, words.length);
  return Array.from({ length: tiles }, (_, t) => {
    const z = words[4 * t + 2], hi = f[4 * t + 1];
    return { lo: f[4 * t], hi: hi >= 3e38 ? Infinity : hi, s0: z & 0xfff, s1: (z >> 12) & 0xfff, m: (z >>> 24) & 0x3f, n: words[4 * t + 3] };
  });
}

/**
 * Decode cluster records (cluster order, glsl/records.glsl layout) into counts, light index lists
 * and, beside each list, its entries' masks of the tile's parts (bit column + TILE_PARTS row).
 * Slots a tile does not use (j >= n: depth-aware culling) hold no cluster and read 0.
 * @param {Uint32Array} words @param {number} clusters @param {number} recordLayers @param {number} capacity
 * @param {{tiles: number, n: (t: number) => number}} [used] clusters each tile uses (default: all)
 */
export function decodeRecords(words, clusters, recordLayers, capacity, used) {
  const stride = recordLayers * 4;
  const counts = new Uint32Array(clusters);
  /** @type {number[][]} */ const lists = [], parts = [];
  let sum = 0, max = 0, overflowed = 0, nonEmpty = 0;
  for (let c = 0; c < clusters; c++) {
    const base = c * stride, n = !used || Math.floor(c / used.tiles) < used.n(c % used.tiles) ? words[base] : 0;
    counts[c] = n;
    const kept = Math.min(n, capacity), list = new Array(kept), mask = new Array(kept);
    for (let k = 0; k < kept; k++) { list[k] = readRecordIndex(words, base, k); mask[k] = readRecordParts(words, base, k); }
    lists.push(list);
    parts.push(mask);
    sum += n; if (n > max) max = n; if (n > capacity) overflowed++; if (n) nonEmpty++;
  }
  const sorted = counts.filter((n) => n > 0).sort();
  const p99 = sorted.length ? sorted[Math.min(sorted.length - 1, Math.floor(0.99 * sorted.length))] : 0;
  return {
    counts, lists, parts,
    stats: {
      clusters, nonEmpty, lightClusterPairs: sum, meanPerCluster: sum / clusters, meanPerNonEmpty: nonEmpty ? sum / nonEmpty : 0,
      p99PerNonEmpty: p99, maxPerCluster: max, overflowed, capacity,
    },
  };
}

/**
 * Decode light bounds records (passes/layout.js BOUNDS_RECORD, glsl/boundsRecord.glsl) of `n` lights.
 * @param {Uint32Array} words raw buffer @param {number} n
 * @returns {{visible: boolean, sphere: number[], rect: number[], slices: number[]}[]}
 */
export function decodeBounds(words, n) {
  const f = new Float32Array(words.buffer, words.byteOffset, words.length);
  return Array.from({ length: n }, (_, i) => {
    /** @param {string} name */
    const texel = (name) => { const o = i * BOUNDS_FLOATS + 4 * BOUNDS_RECORD.indexOf(name); return f.subarray(o, o + 4); };
    const sphere = texel('sphere'), slices = texel('slices');
    return { visible: sphere[3] >= 0, sphere: [...sphere], rect: [...texel('rect')], slices: [slices[0], slices[1]] };
  });
}
