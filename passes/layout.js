// Every layout fact of the GPU structures, defined once: the light store, the bounds records,
// the cluster records, and the sizes of every texture computed from the options, the viewport
// and the device limits. The GLSL gets the same facts as CL_* defines (layoutDefines), so a
// shader never spells one out. Each limit that would be crossed throws a RangeError that says
// which structure, its size, and what to change.

/** RGBA32F texels per light in the light store (glsl/lights.glsl): position+range, radiance+cosOuter, direction+cosInner. */
export const LIGHT_TEXELS = 3;
/** Floats per light in the store. */
export const LIGHT_FLOATS = 4 * LIGHT_TEXELS;
/** Where each field of a light starts among its LIGHT_FLOATS floats (texel 0: position, range; 1: radiance, cosOuter; 2: direction, cosInner). */
export const LIGHT_FIELD = Object.freeze({ position: 0, range: 3, radiance: 4, cosOuter: 7, direction: 8, cosInner: 11 });
/** Lights per row of the light store texture (1536 texels, under WebGL2's 2048 minimum texture size). */
export const LIGHTS_PER_ROW = 512;
/** Stored in place of cos(outer) for point lights; a shader tests `cosOuter > CL_SPOT_TEST`. */
export const POINT_MARK = -2;
/** Threshold between POINT_MARK and any cosine (>= -1). */
export const SPOT_TEST = -1.5;
/** Largest light count: indices are stored in 16 bits. */
export const MAX_LIGHTS = 65536;

/**
 * The bounds record the lightBounds pass writes per light, in texel order (glsl/boundsRecord.glsl):
 * the transform feedback varyings are written in this order, the GLSL reads texel k by its define.
 */
export const BOUNDS_RECORD = Object.freeze(['sphere', 'rect', 'slices', 'apex', 'axis']);
/** RGBA32F texels per bounds record. */
export const BOUNDS_TEXELS = BOUNDS_RECORD.length;
/** Floats per bounds record. */
export const BOUNDS_FLOATS = 4 * BOUNDS_TEXELS;
/** Bounds records per row of the bounds texture (1280 texels). */
export const BOUNDS_PER_ROW = 256;

/**
 * Cluster records (glsl/records.glsl): RGBA32UI texels, uint 0 holds the cluster's light count
 * (which may exceed the capacity: overflow), then two 16-bit light indices per uint, index k in
 * uint RECORD_HEADER_UINTS + (k >> 1), low half for even k.
 */
export const RECORD_HEADER_UINTS = 1;
/** Light indices per record texel (4 uints of two 16-bit halves). */
export const INDICES_PER_TEXEL = 8;

/** Record texels a cluster of `capacity` indices needs. @param {number} capacity */
export function recordTexels(capacity) {
  return Math.ceil((2 * RECORD_HEADER_UINTS + capacity) / INDICES_PER_TEXEL);
}

/**
 * Largest record capacity a device can write in one transform feedback vertex:
 * 126 with the WebGL2 minimum of 64 interleaved components.
 * @param {number} tfComponents MAX_TRANSFORM_FEEDBACK_INTERLEAVED_COMPONENTS
 */
export function maxCapacity(tfComponents) {
  return Math.floor(tfComponents / 4) * INDICES_PER_TEXEL - 2 * RECORD_HEADER_UINTS;
}

/**
 * Index k of the record starting at words[base] (CPU side of glsl/records.glsl).
 * @param {Uint32Array} words @param {number} base @param {number} k
 */
export function readRecordIndex(words, base, k) {
  const v = words[base + RECORD_HEADER_UINTS + (k >> 1)];
  return k & 1 ? v >>> 16 : v & 0xffff;
}

/**
 * Put light i at index k of the record starting at words[base] (the slot must be zero).
 * @param {Uint32Array} words @param {number} base @param {number} k @param {number} i
 */
export function writeRecordIndex(words, base, k, i) {
  words[base + RECORD_HEADER_UINTS + (k >> 1)] |= i << (16 * (k & 1));
}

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
 * The layout facts every program gets as CL_* defines (alongside its own switches).
 * @param {MaskFormatInfo} mask @param {number} capacity
 * @returns {Record<string, number | boolean>}
 */
export function layoutDefines(mask, capacity) {
  /** @type {Record<string, number | boolean>} */
  const d = {
    CL_LIGHT_TEXELS: LIGHT_TEXELS, CL_LIGHTS_PER_ROW: LIGHTS_PER_ROW, CL_SPOT_TEST: SPOT_TEST,
    CL_BOUNDS_TEXELS: BOUNDS_TEXELS, CL_BOUNDS_PER_ROW: BOUNDS_PER_ROW,
    CL_RECORD_HEADER_UINTS: RECORD_HEADER_UINTS, CL_RECORD_TEXELS: recordTexels(capacity), CL_CAPACITY: capacity,
    CL_BITS: mask.bits, CL_MASK_FLOAT: mask.float,
  };
  BOUNDS_RECORD.forEach((name, k) => { d[`CL_BOUNDS_${name.toUpperCase()}`] = k; });
  return d;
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
  const texels = recordTexels(p.capacity);
  if (p.capacity > maxCapacity(p.maxTfComponents)) {
    throw new RangeError(`maxLightsPerCluster=${p.capacity} needs ${texels * 4} transform feedback components, ` +
      `this device allows MAX_TRANSFORM_FEEDBACK_INTERLEAVED_COMPONENTS=${p.maxTfComponents}: ` +
      `maxLightsPerCluster must be at most ${maxCapacity(p.maxTfComponents)}`);
  }
  const recordsPerRow = Math.floor(Math.min(M, 4096) / texels);
  const recordHeight = Math.ceil(clusters / recordsPerRow);
  if (recordHeight > M) {
    // One record per cluster, of a size set by the capacity: neither maxLights nor the mask format changes it.
    throw new RangeError(`cluster records: ${clusters} clusters need ${recordHeight} rows of ${recordsPerRow} records, more than MAX_TEXTURE_SIZE=${M}; ` +
      'use a larger tileSize, fewer slices or a smaller maxLightsPerCluster');
  }
  return {
    tilesX, tilesY, slices: p.slices, clusters, bitsPerTexel, words, groups,
    tileMask: atlas('tile mask', tilesX, tilesY, words, M, advice),
    sliceMask: atlas('slice mask', p.slices, 1, words, M, advice),
    tileOcc: atlas('tile occupancy', tilesX, tilesY, groups, M, advice),
    sliceOcc: atlas('slice occupancy', p.slices, 1, groups, M, advice),
    recordTexels: texels, capacity: p.capacity, recordsPerRow, recordWidth: recordsPerRow * texels, recordHeight,
    storeHeight: Math.ceil(p.maxLights / LIGHTS_PER_ROW), boundsHeight: Math.ceil(p.maxLights / BOUNDS_PER_ROW),
  };
}

/**
 * Bytes of every GPU structure (what the README's memory numbers are made of).
 * @param {Layout} layout @param {MaskFormatInfo} mask @param {boolean} occupancy
 */
export function memoryOf(layout, mask, occupancy) {
  /** @param {{width: number, height: number}} a @param {number} bpt */
  const tex = (a, bpt) => a.width * a.height * bpt;
  const records = layout.recordWidth * layout.recordHeight * 16;
  const bounds = BOUNDS_TEXELS * BOUNDS_PER_ROW * layout.boundsHeight * 16;
  const m = {
    lightStore: LIGHT_TEXELS * LIGHTS_PER_ROW * layout.storeHeight * 16,
    bounds: 2 * bounds, // transform feedback buffer + texture copy
    tileMask: tex(layout.tileMask, mask.bytesPerTexel),
    sliceMask: tex(layout.sliceMask, mask.bytesPerTexel),
    occupancy: occupancy ? tex(layout.tileOcc, 4) + tex(layout.sliceOcc, 4) : 0,
    records: 2 * records, // transform feedback buffer + texture copy
  };
  return { ...m, total: Object.values(m).reduce((a, b) => a + b, 0) };
}
