// The order the light store keeps its lights in (option lightOrder: 'spatial'): along a Z-order
// curve through their positions. Compaction finds a cluster's lights by walking its tile and
// slice masks 32 lights a word; with lights indexed at random across the scene a cluster's few
// lights spread over nearly every word (about one candidate a word), while lights near in space
// and near in index fill a few words. Measured on the plaza: compaction 1.8x-2.3x faster at
// 4,096-65,536 lights (docs/benchmark.md, "The lights' order").
//
// The store's slots are this order; the application's indices stay what it set (getLight,
// setLight, readClusters). Lists are ascending in slots, and the brute-force loop runs over
// slots too, so the clustered image still equals it exactly.

/**
 * The light in slot s under an order that a sort made (slot -> index for the slots below its
 * length; at and above it, and without an order, slot = index: src/lightStore.js).
 * @param {Int32Array | null} order @param {number} s
 */
export const lightInSlot = (order, s) => (order && s < order.length ? order[s] : s);

/** Cells a side of the curve's grid (10 bits an axis, a 30-bit key). */
const CELLS = 1024;

/** Spread the 10 low bits of v two bits apart (bit k goes to bit 3k). @param {number} v */
function spread3(v) {
  v &= 0x3ff;
  v = (v | (v << 16)) & 0x030000ff;
  v = (v | (v << 8)) & 0x0300f00f;
  v = (v | (v << 4)) & 0x030c30c3;
  v = (v | (v << 2)) & 0x09249249;
  return v;
}

/**
 * The slots of n lights in Z-order: slot s holds light out[s]. The grid's cells are cubes over the
 * lights' bounding box (a flat scene keeps its two long axes' locality); ties keep index order.
 * A light without a position (never set) takes the box's lowest cell. O(n): a 3-pass radix sort of the keys.
 * @param {number} n @param {(i: number) => ArrayLike<number> | null} position light i's position, or null
 * @returns {Int32Array}
 */
export function zOrder(n, position) {
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < n; i++) {
    const p = position(i);
    if (p) for (let a = 0; a < 3; a++) { lo[a] = Math.min(lo[a], p[a]); hi[a] = Math.max(hi[a], p[a]); }
  }
  const side = Math.max(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
  const scale = side > 0 && Number.isFinite(side) ? CELLS / side : 0;
  const cell = (/** @type {number} */ v, /** @type {number} */ a) => Math.min(CELLS - 1, Math.max(0, Math.floor((v - lo[a]) * scale)));
  const keys = new Int32Array(n);
  for (let i = 0; i < n; i++) {
    const p = position(i);
    keys[i] = p ? (spread3(cell(p[0], 0)) << 2) | (spread3(cell(p[1], 1)) << 1) | spread3(cell(p[2], 2)) : 0;
  }
  let order = new Int32Array(n), next = new Int32Array(n);
  for (let i = 0; i < n; i++) order[i] = i;
  const counts = new Int32Array(CELLS);
  for (let shift = 0; shift < 30; shift += 10) { // least significant digit first: stable
    counts.fill(0);
    for (let i = 0; i < n; i++) counts[(keys[order[i]] >> shift) & 0x3ff]++;
    for (let d = 0, sum = 0; d < CELLS; d++) { const c = counts[d]; counts[d] = sum; sum += c; }
    for (let i = 0; i < n; i++) { const j = order[i]; next[counts[(keys[j] >> shift) & 0x3ff]++] = j; }
    [order, next] = [next, order];
  }
  return order;
}
