// Sizes and layouts of every GPU structure, computed in one place from the options, the
// viewport and the device limits. Each limit that would be crossed throws a RangeError that
// says which structure, its size, and what to change.

/** Lights per row of the light store texture (3 texels each: 1536 texels, under WebGL2's 2048 minimum). */
export const LIGHTS_PER_ROW = 512;
/** Lights per row of the bounds texture (5 texels each: 1280 texels). */
export const BOUNDS_PER_ROW = 256;
/** Floats per light in the store (3 RGBA32F texels). */
export const LIGHT_FLOATS = 12;
/** Floats per light in the bounds record (5 RGBA32F texels). */
export const BOUNDS_FLOATS = 20;
/** Largest light count: indices are stored in 16 bits. */
export const MAX_LIGHTS = 65536;

/**
 * @typedef {'rgba8' | 'float'} MaskFormat
 * @typedef {{bits: number, float: boolean, internalFormat: number, format: number, type: number, bytesPerTexel: number}} MaskFormatInfo
 */

/**
 * @param {WebGL2RenderingContext} gl @param {MaskFormat} f
 * @returns {MaskFormatInfo}
 */
export function maskFormatInfo(gl, f) {
  return f === 'float'
    ? { bits: 24, float: true, internalFormat: gl.RGBA32F, format: gl.RGBA, type: gl.FLOAT, bytesPerTexel: 16 }
    : { bits: 8, float: false, internalFormat: gl.RGBA8, format: gl.RGBA, type: gl.UNSIGNED_BYTE, bytesPerTexel: 4 };
}

/**
 * Blocks of blockW x blockH texels, `blocks` of them, packed in rows into one texture.
 * @param {string} what @param {number} blockW @param {number} blockH @param {number} blocks @param {number} maxSize
 * @param {string} advice
 * @returns {{perRow: number, width: number, height: number}}
 */
export function atlas(what, blockW, blockH, blocks, maxSize, advice) {
  const n = Math.max(1, blocks);
  if (blockW > maxSize || blockH > maxSize) {
    throw new RangeError(`${what}: a block of ${blockW}x${blockH} texels exceeds MAX_TEXTURE_SIZE=${maxSize}; ${advice}`);
  }
  const perRow = Math.min(n, Math.floor(maxSize / blockW));
  const rows = Math.ceil(n / perRow);
  const width = perRow * blockW, height = rows * blockH;
  if (height > maxSize) {
    throw new RangeError(`${what}: ${n} blocks of ${blockW}x${blockH} texels need ${width}x${height}, ` +
      `more than MAX_TEXTURE_SIZE=${maxSize}; ${advice}`);
  }
  return { perRow, width, height };
}

/**
 * @typedef {object} Layout
 * @property {number} tilesX
 * @property {number} tilesY
 * @property {number} slices
 * @property {number} clusters
 * @property {number} bitsPerTexel lights per mask texel
 * @property {number} words mask texels per tile for maxLights
 * @property {number} groups occupancy groups (32 words each) for maxLights
 * @property {{perRow: number, width: number, height: number}} tileMask
 * @property {{perRow: number, width: number, height: number}} sliceMask
 * @property {{perRow: number, width: number, height: number}} tileOcc
 * @property {{perRow: number, width: number, height: number}} sliceOcc
 * @property {number} recordTexels uvec4 per cluster record
 * @property {number} capacity light indices a record holds
 * @property {number} recordsPerRow
 * @property {number} recordWidth
 * @property {number} recordHeight
 * @property {number} storeHeight rows of the light store
 * @property {number} boundsHeight rows of the bounds texture
 */

/**
 * @param {{width: number, height: number, tileSize: number, slices: number, maxLights: number,
 *          capacity: number, mask: MaskFormatInfo, maxTextureSize: number, maxTfComponents: number}} p
 * @returns {Layout}
 */
export function computeLayout(p) {
  const tilesX = Math.ceil(p.width / p.tileSize), tilesY = Math.ceil(p.height / p.tileSize);
  const clusters = tilesX * tilesY * p.slices;
  const bitsPerTexel = 4 * p.mask.bits;
  const words = Math.ceil(p.maxLights / bitsPerTexel);
  const groups = Math.ceil(words / 32);
  const M = p.maxTextureSize;
  const advice = 'use a larger tileSize, fewer slices, fewer maxLights or the "float" mask format';
  const recordTexels = Math.ceil((p.capacity + 2) / 8);
  if (recordTexels * 4 > p.maxTfComponents) {
    throw new RangeError(`maxLightsPerCluster=${p.capacity} needs ${recordTexels * 4} transform feedback components, ` +
      `this device allows MAX_TRANSFORM_FEEDBACK_INTERLEAVED_COMPONENTS=${p.maxTfComponents}: ` +
      `maxLightsPerCluster must be at most ${Math.floor(p.maxTfComponents / 4) * 8 - 2}`);
  }
  const recordsPerRow = Math.floor(Math.min(M, 4096) / recordTexels);
  const recordHeight = Math.ceil(clusters / recordsPerRow);
  if (recordHeight > M) {
    throw new RangeError(`cluster records: ${clusters} clusters need ${recordHeight} rows, more than MAX_TEXTURE_SIZE=${M}; ${advice}`);
  }
  const storeHeight = Math.ceil(p.maxLights / LIGHTS_PER_ROW);
  return {
    tilesX, tilesY, slices: p.slices, clusters, bitsPerTexel, words, groups,
    tileMask: atlas('tile mask', tilesX, tilesY, words, M, advice),
    sliceMask: atlas('slice mask', p.slices, 1, words, M, advice),
    tileOcc: atlas('tile occupancy', tilesX, tilesY, groups, M, advice),
    sliceOcc: atlas('slice occupancy', p.slices, 1, groups, M, advice),
    recordTexels, capacity: p.capacity, recordsPerRow, recordWidth: recordsPerRow * recordTexels, recordHeight,
    storeHeight, boundsHeight: Math.ceil(p.maxLights / BOUNDS_PER_ROW),
  };
}

/**
 * Bytes of every GPU structure (what the README's memory numbers are made of).
 * @param {Layout} L @param {MaskFormatInfo} mask @param {boolean} occupancy
 */
export function memoryOf(L, mask, occupancy) {
  /** @param {{width: number, height: number}} a @param {number} bpt */
  const tex = (a, bpt) => a.width * a.height * bpt;
  const records = L.recordWidth * L.recordHeight * 16;
  const bounds = 5 * BOUNDS_PER_ROW * L.boundsHeight * 16;
  const m = {
    lightStore: 3 * LIGHTS_PER_ROW * L.storeHeight * 16,
    bounds: 2 * bounds, // transform feedback buffer + texture copy
    tileMask: tex(L.tileMask, mask.bytesPerTexel),
    sliceMask: tex(L.sliceMask, mask.bytesPerTexel),
    occupancy: occupancy ? tex(L.tileOcc, 4) + tex(L.sliceOcc, 4) : 0,
    records: 2 * records, // transform feedback buffer + texture copy
  };
  return { ...m, total: Object.values(m).reduce((a, b) => a + b, 0) };
}
