// The "cpu" culling mode, the classic approach kept for comparison: the float64 reference culler
// builds every cluster's list on the CPU each frame (the plain clusters: the CPU sees no depth)
// and the pipeline uploads the records. Shading is unchanged (the same records texture, the same
// chunk). When a cluster overflows its record, the CPU also builds the tile and slice masks the
// shader's fallback walks, so no light is dropped here either.

import { TILE_PARTS, convertRecords, depthSteps, writeRecordEntry } from '../passes/layout.js';
import { lightBounds, lightPartMask, sphereDepthsInTile, sphereMeetsCone, tileCone } from './reference/bounds.js';
import { referenceCull } from './reference/culler.js';
import { clusterCoords, clusterSlices, plainTile, tileSlopes } from './reference/grid.js';

/**
 * Records in cluster order (recordLayers * 4 uints each, glsl/records.glsl).
 * @param {import('./reference/grid.js').Grid} g @param {import('../passes/layout.js').Layout} layout
 * @param {import('./reference/bounds.js').ViewLight[]} lights @param {number} capacity
 */
export function cpuRecords(g, layout, lights, capacity) {
  const stride = layout.recordLayers * 4;
  const records = new Uint32Array(layout.clusters * stride);
  const { lists } = referenceCull(g, lights);
  const tile = plainTile(g), f32 = new Float32Array(records.buffer);
  let overflowed = 0;
  lists.forEach((list, c) => {
    const [tx, ty, j] = clusterCoords(g, c), o = c * stride, { d0, d1 } = clusterSlices(g, tile, j), slopes = tileSlopes(g, tx, ty);
    records[o] = list.length;
    f32[o + 1] = d0; f32[o + 2] = d1 < Infinity ? d1 : -1; // the header: the depths the entries' steps divide
    for (let k = 0; k < Math.min(capacity, list.length); k++) {
      // with the GPU's margins: the radius inflated as lightBounds.vert does, the depths as clSphereDepthsInCluster
      const l = lights[list[k]], inflated = { ...l, r: l.r * (1 + 2 ** -10) + Math.hypot(l.cx, l.cy, l.cz) * 2 ** -18 };
      const [a, b] = sphereDepthsInTile(slopes, l.cx, l.cy, l.cz, inflated.r);
      writeRecordEntry(records, o, k, list[k], lightPartMask(g, tx, ty, TILE_PARTS, d0 * (1 - 2 ** -16), d1 * (1 + 2 ** -16), inflated), depthSteps(a, b, f32[o + 1], d1));
    }
    if (list.length > capacity) overflowed++;
  });
  return { records, overflowed };
}

/**
 * Tile and slice mask atlases as the lightRaster pass would draw them.
 * @param {import('./reference/grid.js').Grid} g @param {import('../passes/layout.js').Layout} layout
 * @param {import('./reference/bounds.js').ViewLight[]} lights @param {import('../passes/layout.js').MaskFormatInfo} mask
 */
export function cpuMasks(g, layout, lights, mask) {
  /** @param {{width: number, height: number}} a */
  const make = (a) => (mask.float ? new Float32Array(a.width * a.height * 4) : new Uint8Array(a.width * a.height * 4));
  const tile = make(layout.tileMask), slice = make(layout.sliceMask);
  /** @type {(ReturnType<typeof tileCone> | undefined)[]} */ const cones = [];
  /** @param {Float32Array | Uint8Array} arr @param {{perRow: number, width: number}} a @param {number} bw @param {number} bh @param {number} w @param {number} x @param {number} y @param {number} ch @param {number} bit */
  const set = (arr, a, bw, bh, w, x, y, ch, bit) => {
    const px = (w % a.perRow) * bw + x, py = Math.floor(w / a.perRow) * bh + y;
    const o = (py * a.width + px) * 4 + ch;
    if (mask.float) arr[o] += 2 ** bit; else arr[o] |= 1 << bit;
  };
  lights.forEach((l, i) => {
    const b = lightBounds(g, l);
    if (!b.visible) return;
    const w = Math.floor(i / layout.bitsPerTexel), r = i - w * layout.bitsPerTexel, ch = Math.floor(r / mask.bits), bit = r - ch * mask.bits;
    for (let f = b.f0; f <= b.f1; f++) set(slice, layout.sliceMask, layout.sliceBlock, 1, w, f, 0, ch, bit); // level 0
    for (let ty = b.ty0; ty <= b.ty1; ty++) for (let tx = b.tx0; tx <= b.tx1; tx++) {
      const t = tx + g.tilesX * ty;
      if (sphereMeetsCone(cones[t] || (cones[t] = tileCone(g, tx, ty)), l)) set(tile, layout.tileMask, layout.tilesX, layout.tilesY, w, tx, ty, ch, bit);
    }
  });
  return { tile, slice };
}

/**
 * A frame's lists made on the CPU, as the pipeline uploads them (runCpu).
 * @param {import('./reference/grid.js').Grid} g @param {import('../passes/layout.js').Layout} layout
 * @param {import('./reference/bounds.js').ViewLight[]} lights @param {number} capacity @param {import('../passes/layout.js').MaskFormatInfo} mask
 * @returns {import('../passes/pipeline.js').CpuLists}
 */
export function cpuLists(g, layout, lights, capacity, mask) {
  const made = cpuRecords(g, layout, lights, capacity);
  return { ...made, layers: convertRecords(layout, made.records, true), masks: made.overflowed ? cpuMasks(g, layout, lights, mask) : null };
}
