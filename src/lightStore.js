// The light store: a CPU copy of every light in the packed GPU format and the RGBA32F texture
// the passes read. Only changed lights are uploaded: each texture row remembers the span of
// lights changed since the last upload, and a frame with no change uploads nothing and costs
// one comparison.
// With lightOrder 'spatial' the texture's slots follow the lights' positions (src/lightOrder.js):
// slots 0..count-1 always hold exactly the lights 0..count-1, in Z-order over those that were
// sorted last and in index order after them; every other light sits in the slot of its index.
// A light keeps its slot when it changes (setLight), so only changed lights are uploaded; the
// order is made again when the lights are replaced (setLights from 0), when the count shrinks
// (the lights dropped must leave slots 0..count-1) and when more than a quarter of the counted
// lights were added after the last sort.

import * as check from './check.js';
import { LIGHT_FIELD, LIGHT_FLOATS, LIGHT_TEXELS, LIGHTS_PER_ROW, SPOT_TEST } from '../passes/layout.js';
import { zOrder } from './lightOrder.js';
import { checkLight, packLight } from './lights.js';

/**
 * @param {WebGL2RenderingContext} gl @param {import('../gl/tracker.js').Tracker} tracker
 * @param {number} maxLights @param {'spatial' | 'given'} [lightOrder] the slots' order ('given': slot = index)
 */
export function createLightStore(gl, tracker, maxLights, lightOrder = 'spatial') {
  const rows = Math.ceil(maxLights / LIGHTS_PER_ROW);
  const data = new Float32Array(rows * LIGHTS_PER_ROW * LIGHT_FLOATS);
  /** @type {(ReturnType<typeof checkLight> | null)[]} */
  const specs = new Array(maxLights).fill(null);
  const lo = new Int32Array(rows).fill(LIGHTS_PER_ROW), hi = new Int32Array(rows).fill(-1);
  let dirtyRows = 0;
  let count = 0;
  const slotOf = new Int32Array(maxLights); // slotOf[i]: the slot of light i
  for (let i = 0; i < maxLights; i++) slotOf[i] = i;
  // The last sort's slot -> index (never changed: frames keep it): lights 0..sorted.length-1 fill
  // those slots in Z-order, every later light is in its own slot. null: slot = index everywhere.
  /** @type {Int32Array | null} */ let sorted = null;
  const sortedN = () => (sorted ? sorted.length : 0);
  let version = 0; // bumps on every write: keys caches of facts about the lights
  /** @type {{version: number, count: number, spots: boolean}} */ let spotCache = { version: -1, count: -1, spots: true };
  /** @type {[number, number, number]} */
  let origin = [0, 0, 0];
  /** @type {WebGLTexture | null} */ let texture = null;

  function allocate() {
    texture = tracker.texture();
    gl.bindTexture(gl.TEXTURE_2D, texture);
    gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA32F, LIGHT_TEXELS * LIGHTS_PER_ROW, rows);
    for (const [k, v] of [[gl.TEXTURE_MIN_FILTER, gl.NEAREST], [gl.TEXTURE_MAG_FILTER, gl.NEAREST]]) gl.texParameteri(gl.TEXTURE_2D, k, v);
    gl.bindTexture(gl.TEXTURE_2D, null);
    markAll();
  }

  function markAll() {
    version++;
    lo.fill(0); hi.fill(LIGHTS_PER_ROW - 1); dirtyRows = rows;
  }

  /**
   * Lights 0..n-1 into slots 0..n-1 in Z-order, every later light into the slot of its index; the
   * packed copy follows, and all of it is uploaded at the next update(). ('given': nothing to do.)
   * @param {number} n
   */
  function sortSlots(n) {
    if (lightOrder !== 'spatial' || (n === 0 && !sorted)) return; // slot = index already
    const before = data.slice(), was = slotOf.slice();
    const z = zOrder(n, (i) => specs[i]?.position ?? null);
    for (let s = 0; s < n; s++) slotOf[z[s]] = s;
    for (let i = n; i < maxLights; i++) slotOf[i] = i;
    for (let i = 0; i < maxLights; i++) {
      if (was[i] !== slotOf[i]) data.set(before.subarray(was[i] * LIGHT_FLOATS, (was[i] + 1) * LIGHT_FLOATS), slotOf[i] * LIGHT_FLOATS);
    }
    sorted = n > 0 ? z : null;
    markAll();
  }

  /** @param {number} i */
  function mark(i) {
    version++;
    const r = (i / LIGHTS_PER_ROW) | 0, c = i - r * LIGHTS_PER_ROW;
    if (hi[r] < 0) dirtyRows++;
    if (c < lo[r]) lo[r] = c;
    if (c > hi[r]) hi[r] = c;
  }

  return {
    get texture() { return texture; },
    get count() { return count; },
    get data() { return data; },
    get origin() { return origin; },
    get dirty() { return dirtyRows > 0; },
    allocate,

    /** Is any of the lights 0..count-1 a spot? (Scans only after a change.) */
    hasSpots() {
      if (spotCache.version !== version || spotCache.count !== count) {
        let spots = false;
        for (let i = 0; i < count && !spots; i++) spots = data[i * LIGHT_FLOATS + LIGHT_FIELD.cosOuter] > SPOT_TEST;
        spotCache = { version, count, spots };
      }
      return spotCache.spots;
    },

    /** @param {number} n */
    setCount(n) {
      count = check.int('lightCount', n, 0, maxLights);
      if (count < sortedN() || count - sortedN() > count / 4) sortSlots(count);
    },

    /**
     * The light in each slot below its length (slot -> index; at and above it slot = index), or
     * null while every slot holds the light of its index. Replaced, never changed, by a new sort.
     */
    get order() { return sorted; },

    /** The packed lights in index order (a copy: the GPU's copy is in slot order). */
    packedInIndexOrder() {
      if (!sorted) return data.slice();
      const out = new Float32Array(data.length);
      for (let i = 0; i < maxLights; i++) out.set(data.subarray(slotOf[i] * LIGHT_FLOATS, (slotOf[i] + 1) * LIGHT_FLOATS), i * LIGHT_FLOATS);
      return out;
    },

    /** Check every light first, then write: a rejected call changes nothing. @param {number} start @param {import('./lights.js').LightSpec[]} list */
    set(start, list) {
      check.int('start index', start, 0, maxLights);
      if (!Array.isArray(list)) throw new TypeError(`lights=${check.show(list)}, must be an array of light objects`);
      if (start + list.length > maxLights) {
        throw new RangeError(`lights ${start}..${start + list.length - 1}: index ${start + list.length - 1} is out of range, ` +
          `must be < maxLights=${maxLights} (create with a larger maxLights)`);
      }
      const checked = list.map((l, k) => checkLight(start + k, l));
      checked.forEach((l, k) => {
        const i = start + k;
        specs[i] = l;
        packLight(data, slotOf[i], l, origin);
        mark(slotOf[i]);
      });
    },

    /**
     * setLights(list) from index 0: write them, make their number the count, and (lightOrder
     * 'spatial') put them in Z-order. Checked first: a rejected call changes nothing.
     * @param {import('./lights.js').LightSpec[]} list
     */
    replace(list) {
      this.set(0, list);
      count = list.length;
      sortSlots(count);
    },

    /** @param {number} i */
    get(i) {
      check.int('light index', i, 0, maxLights - 1);
      const l = specs[i];
      if (!l) return null;
      /** @type {import('./lights.js').LightSpec} */
      const out = { type: /** @type {'point' | 'spot'} */ (l.type), position: [...l.position], color: [...l.color], intensity: l.intensity, range: l.range };
      if (l.type === 'spot') Object.assign(out, { direction: [...l.direction], innerConeAngle: l.inner, outerConeAngle: l.outer });
      return out;
    },

    /** @param {ArrayLike<number>} o */
    setOrigin(o) {
      const v = check.vec('origin', o, 3);
      origin = [v[0], v[1], v[2]];
      specs.forEach((l, i) => { if (l) packLight(data, slotOf[i], l, origin); });
      markAll();
    },

    /** Upload the changed spans of each row. Returns the number of texSubImage2D calls. */
    upload() {
      if (dirtyRows === 0) return 0;
      gl.bindTexture(gl.TEXTURE_2D, texture);
      let calls = 0;
      for (let r = 0; r < rows; r++) {
        if (hi[r] < 0) continue;
        const n = hi[r] - lo[r] + 1;
        gl.texSubImage2D(gl.TEXTURE_2D, 0, LIGHT_TEXELS * lo[r], r, LIGHT_TEXELS * n, 1, gl.RGBA, gl.FLOAT, data,
          (r * LIGHTS_PER_ROW + lo[r]) * LIGHT_FLOATS);
        lo[r] = LIGHTS_PER_ROW; hi[r] = -1;
        calls++;
      }
      dirtyRows = 0;
      gl.bindTexture(gl.TEXTURE_2D, null);
      return calls;
    },
    markAll,
  };
}
