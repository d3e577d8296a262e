// The CPU reference culler: the exact light set of every cluster by the rules of bounds.js, in
// float64, from the same packed light data the GPU reads. Tests compare the GPU lists with it,
// and the "cpu" culling mode (src/cpuCulling.js, the classic approach) uses the same rules.

import { LIGHT_FIELD as F, LIGHT_FLOATS, SPOT_TEST } from '../../passes/layout.js';
import { lightBounds, lightMeetsCluster, sphereMeetsCone, spotSphere, tileCone } from './bounds.js';
import { clusterIndex, clusterSlices, plainTile } from './grid.js';

/**
 * Lights of the packed store format (glsl/lights.glsl) in view space.
 * @param {ArrayLike<number>} view column-major world (relative to the origin) to view
 * @param {ArrayLike<number>} packed 12 floats per light @param {number} count
 * @returns {import('./bounds.js').ViewLight[]}
 */
export function viewLights(view, packed, count) {
  const m = view;
  const out = [];
  for (let i = 0; i < count; i++) {
    const o = i * LIGHT_FLOATS;
    const px = packed[o + F.position], py = packed[o + F.position + 1], pz = packed[o + F.position + 2], range = packed[o + F.range];
    const ax = m[0] * px + m[4] * py + m[8] * pz + m[12];
    const ay = m[1] * px + m[5] * py + m[9] * pz + m[13];
    const az = m[2] * px + m[6] * py + m[10] * pz + m[14];
    const cosOuter = packed[o + F.cosOuter];
    const spot = cosOuter > SPOT_TEST;
    let dx = 0, dy = 0, dz = -1, sinOuter = 0, cx = ax, cy = ay, cz = az, r = range;
    if (spot) {
      const wx = packed[o + F.direction], wy = packed[o + F.direction + 1], wz = packed[o + F.direction + 2];
      dx = m[0] * wx + m[4] * wy + m[8] * wz;
      dy = m[1] * wx + m[5] * wy + m[9] * wz;
      dz = m[2] * wx + m[6] * wy + m[10] * wz;
      const len = Math.hypot(dx, dy, dz);
      dx /= len; dy /= len; dz /= len;
      sinOuter = Math.sqrt(Math.max(0, 1 - cosOuter * cosOuter));
      const [off, rad] = spotSphere(range, cosOuter, sinOuter);
      cx = ax + dx * off; cy = ay + dy * off; cz = az + dz * off; r = rad;
    }
    out.push({ cx, cy, cz, r, spot, ax, ay, az, range, dx, dy, dz, cosOuter: spot ? cosOuter : -2, sinOuter });
  }
  return out;
}

/**
 * Exact per-cluster light lists (ascending indices). `tiles` gives each tile's clusters
 * (grid.js tileClusters; depth-aware culling reads them back from the GPU with
 * readDepthBounds()); without it every tile has the plain clusters, one per slice.
 * @param {import('./grid.js').Grid} g @param {import('./bounds.js').ViewLight[]} lights
 * @param {import('./grid.js').TileClusters[]} [tiles] one per tile, index tx + tilesX * ty
 * @returns {{counts: Uint32Array, lists: number[][]}}
 */
export function referenceCull(g, lights, tiles) {
  const lists = Array.from({ length: g.clusterCount }, () => /** @type {number[]} */ ([]));
  /** @type {(ReturnType<typeof tileCone> | undefined)[]} */
  const cones = new Array(g.tilesX * g.tilesY);
  const plain = plainTile(g);
  /** @type {ReturnType<typeof clusterSlices>[][]} */ const slicesOf = [];
  lights.forEach((l, i) => {
    const b = lightBounds(g, l);
    if (!b.visible) return;
    for (let ty = b.ty0; ty <= b.ty1; ty++) {
      for (let tx = b.tx0; tx <= b.tx1; tx++) {
        const t = tx + g.tilesX * ty;
        const cone = cones[t] || (cones[t] = tileCone(g, tx, ty));
        if (!sphereMeetsCone(cone, l)) continue;
        const tile = tiles ? tiles[t] : plain;
        const cs = slicesOf[t] || (slicesOf[t] = Array.from({ length: tile.n }, (_, j) => clusterSlices(g, tile, j)));
        cs.forEach((c, j) => {
          if (c.f1 < b.f0 || c.f0 > b.f1) return;
          if (lightMeetsCluster(g, tx, ty, c.d0, c.d1, l)) lists[clusterIndex(g, tx, ty, j)].push(i);
        });
      }
    }
  });
  return { counts: Uint32Array.from(lists, (l) => l.length), lists };
}

/**
 * Compare GPU lists with the reference. The GPU may keep a conservative superset; it must never
 * miss a light. Overflowed GPU clusters (count > capacity) are compared by count only.
 * @param {{counts: Uint32Array, lists: number[][]}} ref
 * @param {{counts: Uint32Array, lists: number[][], capacity: number}} gpu
 */
export function compareLists(ref, gpu) {
  let falseNegatives = 0, extra = 0, refPairs = 0, equalClusters = 0, unordered = 0;
  /** @type {string[]} */ const examples = [];
  for (let c = 0; c < ref.lists.length; c++) {
    const want = ref.lists[c], got = gpu.lists[c];
    refPairs += want.length;
    if (gpu.counts[c] > gpu.capacity) {
      if (gpu.counts[c] < want.length) { falseNegatives += want.length - gpu.counts[c]; examples.push(`cluster ${c}: overflow count ${gpu.counts[c]} < ${want.length}`); }
      else extra += gpu.counts[c] - want.length;
      continue;
    }
    for (let k = 1; k < got.length; k++) if (got[k] <= got[k - 1]) unordered++;
    const have = new Set(got), need = new Set(want);
    for (const i of want) if (!have.has(i)) { falseNegatives++; if (examples.length < 8) examples.push(`cluster ${c}: light ${i} missing`); }
    for (const i of got) if (!need.has(i)) extra++;
    if (got.length === want.length && want.every((v, k) => v === got[k])) equalClusters++;
  }
  return {
    falseNegatives, unordered, extraPairs: extra, refPairs, equalClusters, clusters: ref.lists.length,
    falsePositiveRatio: refPairs ? (refPairs + extra) / refPairs : 1, examples,
  };
}
