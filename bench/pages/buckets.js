// A world-space bucket grid of the lights (2D, over x and z), so that the culling counts can ask
// "which lights truly reach this fragment" without a loop over every light: each bucket holds
// every light whose sphere's x/z square, widened by a margin far above float32 error, overlaps
// the bucket. It only prunes lights that cannot reach; the reach test itself stays the shader's
// (probes.js). A check mode runs the full loop as well and compares (the test does).

import { LIGHT_FLOATS } from 'webgl-clustered-lights';

/**
 * @param {Float32Array} packed the light store's CPU copy (LIGHT_FLOATS per light: x, y, z, range, ...)
 * @param {number} count lights
 */
export function buildBuckets(packed, count) {
  let x0 = Infinity, z0 = Infinity, x1 = -Infinity, z1 = -Infinity, maxR = 0;
  for (let i = 0; i < count; i++) {
    const o = i * LIGHT_FLOATS, r = packed[o + 3];
    x0 = Math.min(x0, packed[o] - r); x1 = Math.max(x1, packed[o] + r);
    z0 = Math.min(z0, packed[o + 2] - r); z1 = Math.max(z1, packed[o + 2] + r);
    maxR = Math.max(maxR, r);
  }
  if (!count) { x0 = z0 = 0; x1 = z1 = 1; maxR = 1; }
  // About half a range per bucket, at most 256 x 256 buckets.
  const cell = Math.max(maxR / 2, (x1 - x0) / 256, (z1 - z0) / 256, 1e-3);
  const nx = Math.max(1, Math.ceil((x1 - x0) / cell)), nz = Math.max(1, Math.ceil((z1 - z0) / cell));
  /** @type {number[][]} */ const lists = Array.from({ length: nx * nz }, () => []);
  for (let i = 0; i < count; i++) {
    const o = i * LIGHT_FLOATS, r = packed[o + 3] * 1.001 + 0.01; // 1 cm margin: float32 error at 100 m is ~4 um
    const a = Math.max(0, Math.floor((packed[o] - r - x0) / cell)), b = Math.min(nx - 1, Math.floor((packed[o] + r - x0) / cell));
    const c = Math.max(0, Math.floor((packed[o + 2] - r - z0) / cell)), d = Math.min(nz - 1, Math.floor((packed[o + 2] + r - z0) / cell));
    for (let z = c; z <= d; z++) for (let x = a; x <= b; x++) lists[x + nx * z].push(i);
  }
  const total = lists.reduce((s, l) => s + l.length, 0);
  const W = 4096, rows = Math.max(1, Math.ceil(total / W));
  const cells = new Int32Array(nx * nz * 2), indices = new Int32Array(W * rows);
  let at = 0;
  lists.forEach((l, k) => { cells[2 * k] = at; cells[2 * k + 1] = l.length; indices.set(l, at); at += l.length; });
  return { origin: [x0, z0], cell, nx, nz, cells, indices, indexWidth: W, indexRows: rows, total, maxPerBucket: Math.max(...lists.map((l) => l.length)) };
}

/**
 * Upload a bucket grid as two integer textures (RG32I bucket table, R32I index list).
 * @param {WebGL2RenderingContext} gl @param {ReturnType<typeof buildBuckets>} b
 */
export function uploadBuckets(gl, b) {
  const tex = (/** @type {number} */ fmt, /** @type {number} */ f, /** @type {number} */ w, /** @type {number} */ h, /** @type {Int32Array} */ data) => {
    const t = gl.createTexture();
    gl.bindTexture(gl.TEXTURE_2D, t);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
    gl.texImage2D(gl.TEXTURE_2D, 0, fmt, w, h, 0, f, gl.INT, data);
    gl.bindTexture(gl.TEXTURE_2D, null);
    return t;
  };
  return {
    cells: tex(gl.RG32I, gl.RG_INTEGER, b.nx, b.nz, b.cells),
    indices: tex(gl.R32I, gl.RED_INTEGER, b.indexWidth, b.indexRows, b.indices),
    uniforms: { uBucketOrigin: b.origin, uBucketCell: b.cell, uBucketDims: [b.nx, b.nz] },
  };
}
