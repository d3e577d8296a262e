// The cluster grid: the ONE definition of tiles, slices and cluster volumes.
// glsl/grid.glsl implements the same formulas in float32; the CPU reference culler
// (src/reference/culler.js) uses these in float64. Keep the two in step (test/grid.test.js and
// the GPU-vs-reference tests watch it).
//
//   tiles   tilesX = ceil(width / tileSize), tilesY = ceil(height / tileSize); tile (tx, ty)
//           holds the pixels x in [tx*T, (tx+1)*T), y in [ty*T, (ty+1)*T), y counted from the
//           bottom like gl_FragCoord.
//   fine slices  F = REFINE * slices of view depth d = -z_view. Fine slice 0 is [near, sliceNear);
//           fine slices 1..F-1 split [sliceNear, far) exponentially (Olsson et al. 2012):
//             fine(d) = 0                                                  if d < sliceNear
//                     = min(F-1, 1 + floor(log2(d / sliceNear) * (F-1) / log2(far / sliceNear)))
//           The last one also holds everything beyond far (infinite far planes, far geometry).
//           A slice is REFINE consecutive fine slices: slice(d) = fine(d) / REFINE.
//   clusters  every tile has up to `slices` clusters. A tile covers the fine slices [s0, s1]
//           of its depth range [lo, hi] (depth-aware culling: the depths of the tile's geometry;
//           without it the whole range, [near, far+]) and groups them by a level m in 0..2 into
//           aligned runs of 2^m fine slices, the smallest m that gives at most `slices` runs.
//           Cluster j of the tile is run (s0 >> m) + j, its depths clipped to [lo, hi]. Without
//           depth every tile has m = 2: cluster j is slice j, the plain grid. A run of 2^m aligned
//           fine slices lies inside one slice, so a depth-aware cluster never holds more volume
//           (or lights) than the plain cluster around it.
//   cluster index = tx + tilesX * (ty + tilesY * j)

import { REFINE, REFINE_BITS } from '../../passes/layout.js';
import * as check from '../check.js';

/** Fine slices per slice (passes/layout.js): depth-aware clusters refine a slice down to one fine slice. */
export { REFINE };

/**
 * Projection parameters the culling needs. Only perspective projections whose clip w is -z
 * (OpenGL / gl-matrix convention, any near/far/depth mapping, off-axis allowed) are supported.
 * @typedef {object} ProjectionParams
 * @property {number} p00 x scale
 * @property {number} p11 y scale
 * @property {number} p02 x offset from z (off-axis frusta)
 * @property {number} p12 y offset from z
 * @property {number} p22 depth: z_ndc = (p22 * z_view + p23) / d
 * @property {number} p23
 */

/**
 * A resolved grid: everything the passes and the reference need to place a point or a light.
 * @typedef {object} Grid
 * @property {number} width viewport width in pixels
 * @property {number} height viewport height in pixels
 * @property {number} tileSize tile edge in pixels
 * @property {number} tilesX
 * @property {number} tilesY
 * @property {number} slices clusters per tile (the plain grid's slices)
 * @property {number} fineSlices REFINE * slices
 * @property {number} near view depth of the near plane (> 0)
 * @property {number} far slicing far distance (> sliceNear; may be below the projection's far)
 * @property {number} sliceNear end of fine slice 0
 * @property {number} sliceScale (F-1) / log2(far / sliceNear), F = fineSlices
 * @property {number} clusterCount tilesX * tilesY * slices
 * @property {ProjectionParams} proj
 * @property {number} lodPixels light level of detail: lights narrower than this many pixels are skipped (0: off)
 */

/**
 * Read the perspective parameters from a column-major 4x4 projection matrix.
 * @param {ArrayLike<number>} m
 * @returns {ProjectionParams}
 */
export function projectionParams(m) {
  check.vec('projection', m, 16);
  // Row 3 must be (0, 0, -k, 0): w = -k*z. We divide rows 0/1 by k so any k > 0 works.
  const k = -m[11];
  if (!(k > 0) || m[3] !== 0 || m[7] !== 0 || m[15] !== 0) {
    throw new RangeError(`projection=[.. m[3]=${m[3]}, m[7]=${m[7]}, m[11]=${m[11]}, m[15]=${m[15]}], ` +
      'must be a perspective matrix with clip w = -z (m[3]=m[7]=m[15]=0, m[11]<0); orthographic projections are not supported');
  }
  if (m[4] !== 0 || m[1] !== 0 || m[12] !== 0 || m[13] !== 0) {
    throw new RangeError(`projection=[m[1]=${m[1]}, m[4]=${m[4]}, m[12]=${m[12]}, m[13]=${m[13]}], ` +
      'must have no skew or translation in x/y (these must be 0)');
  }
  if (!(m[0] > 0) || !(m[5] > 0)) {
    throw new RangeError(`projection m[0]=${m[0]}, m[5]=${m[5]}, must both be > 0`);
  }
  return { p00: m[0] / k, p11: m[5] / k, p02: m[8] / k, p12: m[9] / k, p22: m[10] / k, p23: m[14] / k };
}

/**
 * Near and far distances of a standard OpenGL perspective matrix (depth -1..1, finite far).
 * Returns null where they cannot be read (infinite far, reversed or [0,1] depth): the caller
 * must then pass near/far explicitly.
 * @param {ArrayLike<number>} m
 * @returns {{near: number, far: number} | null}
 */
export function nearFarFromProjection(m) {
  const a = m[10], b = m[14];
  const near = b / (a - 1), far = b / (a + 1);
  if (Number.isFinite(near) && Number.isFinite(far) && near > 0 && far > near) return { near, far };
  return null;
}

/**
 * Default end of slice 0 when the caller gives none: far/500, kept within [near, 1000*near]
 * (and below far). A tiny near then costs one slice instead of squeezing every slice towards the
 * camera, and a huge far (1e7) does not swallow the whole scene into slice 0.
 * @param {number} near @param {number} far
 */
export function defaultSliceNear(near, far) {
  return Math.min(Math.max(near, Math.min(far / 500, near * 1000)), far);
}

/**
 * Build a grid. All numbers are checked; the error names the bad value.
 * @param {{width: number, height: number, tileSize: number, slices: number, near: number, far: number,
 *          sliceNear?: number | null, projection: ArrayLike<number>, lodPixels?: number}} p
 * @returns {Grid}
 */
export function makeGrid(p) {
  const width = check.int('width', p.width, 1, 1 << 16);
  const height = check.int('height', p.height, 1, 1 << 16);
  const tileSize = check.int('tileSize', p.tileSize, 1, 4096);
  const slices = check.int('slices', p.slices, 1, 4096);
  const near = check.num('near', p.near, 0, Infinity, { minOpen: true });
  const far = check.num('far', p.far, near, Infinity, { minOpen: true });
  const sliceNear = p.sliceNear == null ? defaultSliceNear(near, far)
    : check.num('sliceNear', p.sliceNear, near, far, { maxOpen: true });
  const proj = projectionParams(p.projection);
  const tilesX = Math.ceil(width / tileSize), tilesY = Math.ceil(height / tileSize);
  const ratio = Math.log2(far / sliceNear), fineSlices = REFINE * slices;
  return {
    width, height, tileSize, tilesX, tilesY, slices, fineSlices, near, far, sliceNear,
    sliceScale: ratio > 0 ? (fineSlices - 1) / ratio : 0,
    clusterCount: tilesX * tilesY * slices, proj,
    lodPixels: check.int('lodPixels', p.lodPixels ?? 0, 0, 4096),
  };
}

/**
 * Fine slice of a view depth d (= -z_view). NaN and depths before sliceNear give 0.
 * @param {Grid} g @param {number} d
 * @returns {number}
 */
export function fineSliceOfDepth(g, d) {
  if (!(d >= g.sliceNear) || g.sliceScale === 0) return 0;
  const t = Math.floor(Math.log2(d / g.sliceNear) * g.sliceScale);
  return Math.min(g.fineSlices - 1, 1 + Math.max(0, t));
}

/**
 * Slice (REFINE fine slices) of a view depth d.
 * @param {Grid} g @param {number} d
 * @returns {number}
 */
export function sliceOfDepth(g, d) {
  return fineSliceOfDepth(g, d) >> REFINE_BITS;
}

/**
 * View-depth interval [d0, d1) of fine slice f: fine slice 0 starts at near, the last ends at +Infinity.
 * @param {Grid} g @param {number} f
 * @returns {[number, number]}
 */
export function fineSliceDepthRange(g, f) {
  const F = g.fineSlices;
  /** @param {number} k */
  const at = (k) => g.sliceNear * Math.pow(g.far / g.sliceNear, (k - 1) / (F - 1));
  const d0 = f === 0 ? g.near : at(f);
  const d1 = f >= F - 1 ? Infinity : at(f + 1);
  return [d0, d1];
}

/**
 * View-depth interval [d0, d1) of slice s (fine slices REFINE*s .. REFINE*s + REFINE-1).
 * @param {Grid} g @param {number} s
 * @returns {[number, number]}
 */
export function sliceDepthRange(g, s) {
  return [fineSliceDepthRange(g, s * REFINE)[0], fineSliceDepthRange(g, Math.min(g.fineSlices - 1, s * REFINE + REFINE - 1))[1]];
}

/**
 * The clusters of one tile (see the top of this file).
 * @typedef {object} TileClusters
 * @property {number} lo nearest view depth the tile's lists serve
 * @property {number} hi farthest (Infinity: unbounded)
 * @property {number} s0 fine slice of lo
 * @property {number} s1 fine slice of hi
 * @property {number} m level: clusters are aligned runs of 2^m fine slices
 * @property {number} n clusters of the tile (0: none, lo > hi)
 */

/**
 * The clusters of a tile whose lists serve the view depths [lo, hi] (lo > hi: none).
 * @param {Grid} g @param {number} lo @param {number} hi
 * @returns {TileClusters}
 */
export function tileClusters(g, lo, hi) {
  if (!(lo <= hi)) return { lo, hi, s0: 0, s1: -1, m: 0, n: 0 };
  const s0 = fineSliceOfDepth(g, lo), s1 = hi === Infinity ? g.fineSlices - 1 : fineSliceOfDepth(g, hi);
  let m = 0;
  while ((s1 >> m) - (s0 >> m) + 1 > g.slices) m++;
  return { lo, hi, s0, s1, m, n: (s1 >> m) - (s0 >> m) + 1 };
}

/** The clusters of a tile without depth-aware culling: every depth, cluster j = slice j. @param {Grid} g */
export function plainTile(g) {
  return tileClusters(g, g.near, Infinity);
}

/**
 * Fine slices [f0, f1] and view depths [d0, d1] (d1 = Infinity: open) of cluster j of a tile.
 * @param {Grid} g @param {TileClusters} t @param {number} j 0 <= j < t.n
 * @returns {{f0: number, f1: number, d0: number, d1: number}}
 */
export function clusterSlices(g, t, j) {
  const c = (t.s0 >> t.m) + j;
  const f0 = Math.max(t.s0, c << t.m), f1 = Math.min(t.s1, ((c + 1) << t.m) - 1);
  return { f0, f1, d0: Math.max(t.lo, fineSliceDepthRange(g, f0)[0]), d1: Math.min(t.hi, fineSliceDepthRange(g, f1)[1]) };
}

/**
 * Tile of a pixel position (gl_FragCoord convention), clamped into the grid.
 * @param {Grid} g @param {number} px @param {number} py
 * @returns {[number, number]}
 */
export function tileOfPixel(g, px, py) {
  const tx = Math.min(g.tilesX - 1, Math.max(0, Math.floor(px / g.tileSize)));
  const ty = Math.min(g.tilesY - 1, Math.max(0, Math.floor(py / g.tileSize)));
  return [tx, ty];
}

/** @param {Grid} g @param {number} tx @param {number} ty @param {number} s */
export function clusterIndex(g, tx, ty, s) {
  return tx + g.tilesX * (ty + g.tilesY * s);
}

/**
 * Inverse of clusterIndex.
 * @param {Grid} g @param {number} c
 * @returns {[number, number, number]}
 */
export function clusterCoords(g, c) {
  const tx = c % g.tilesX, r = (c - tx) / g.tilesX;
  const ty = r % g.tilesY;
  return [tx, ty, (r - ty) / g.tilesY];
}

/**
 * View-space slope (x/d) of a pixel x coordinate; likewise slopeOfPixelY. x_ndc = p00*s - p02.
 * @param {Grid} g @param {number} px
 */
export function slopeOfPixelX(g, px) {
  return ((2 * px) / g.width - 1 + g.proj.p02) / g.proj.p00;
}
/** @param {Grid} g @param {number} py */
export function slopeOfPixelY(g, py) {
  return ((2 * py) / g.height - 1 + g.proj.p12) / g.proj.p11;
}
/** Pixel x of a view-space slope s = x/d (inverse of slopeOfPixelX). @param {Grid} g @param {number} s */
export function pixelOfSlopeX(g, s) {
  return (g.proj.p00 * s - g.proj.p02 + 1) * 0.5 * g.width;
}
/** @param {Grid} g @param {number} s */
export function pixelOfSlopeY(g, s) {
  return (g.proj.p11 * s - g.proj.p12 + 1) * 0.5 * g.height;
}

/**
 * Pixels bounding tile (tx, ty): [x0, y0, x1, y1]. The last tile column/row ends at the viewport
 * edge, not at a whole tile (glsl/grid.glsl clTilePixels).
 * @param {Grid} g @param {number} tx @param {number} ty
 * @returns {[number, number, number, number]}
 */
export function tilePixels(g, tx, ty) {
  const T = g.tileSize;
  return [tx * T, ty * T, Math.min((tx + 1) * T, g.width), Math.min((ty + 1) * T, g.height)];
}

/**
 * Slopes bounding tile (tx, ty): [sx0, sx1, sy0, sy1].
 * @param {Grid} g @param {number} tx @param {number} ty
 * @returns {[number, number, number, number]}
 */
export function tileSlopes(g, tx, ty) {
  const [x0, y0, x1, y1] = tilePixels(g, tx, ty);
  return [slopeOfPixelX(g, x0), slopeOfPixelX(g, x1), slopeOfPixelY(g, y0), slopeOfPixelY(g, y1)];
}

/**
 * Tile (tx, ty) cut into `parts` x `parts` parts at the pixels k / parts of the way across it (the
 * last column/row of tiles ends at the viewport edge, as in tileSlopes): the slopes of the cuts
 * in x and in y, edges included (parts + 1 each; glsl/tests.glsl clTileParts).
 * @param {Grid} g @param {number} tx @param {number} ty @param {number} parts
 * @returns {{x: number[], y: number[]}}
 */
export function tileParts(g, tx, ty, parts) {
  const [x0, y0, x1, y1] = tilePixels(g, tx, ty);
  const x = [], y = [];
  for (let k = 0; k <= parts; k++) {
    x.push(slopeOfPixelX(g, k === parts ? x1 : x0 + (x1 - x0) * (k / parts)));
    y.push(slopeOfPixelY(g, k === parts ? y1 : y0 + (y1 - y0) * (k / parts)));
  }
  return { x, y };
}

/**
 * The part (column, row) of tile (tx, ty)'s `parts` x `parts` that pixel (px, py) of the tile
 * lies in (glsl/grid.glsl clPartOfPixel).
 * @param {Grid} g @param {number} tx @param {number} ty @param {number} parts @param {number} px @param {number} py
 * @returns {[number, number]}
 */
export function partOfPixel(g, tx, ty, parts, px, py) {
  const [x0, y0, x1, y1] = tilePixels(g, tx, ty);
  /** @param {number} p @param {number} lo @param {number} hi */
  const part = (p, lo, hi) => Math.min(parts - 1, Math.max(0, Math.floor((p - lo) * (parts / (hi - lo)))));
  return [part(px, x0, x1), part(py, y0, y1)];
}
