// The lights of the public object: the CPU light store (set, read, count, origin) and lights
// that live on the GPU. src/clusteredLighting.js merges these members into the object it
// returns; they follow its rules (after dispose() they throw). They are CPU work only, so they
// keep working and checking while the context is lost: on restore the store is uploaded whole.

import { StateError } from '../gl/errors.js';
import * as check from './check.js';
import { lightInSlot } from './lightOrder.js';

/**
 * The lights' members of the public object (README "The object"), over the store and the light source.
 * @param {ReturnType<typeof import('./lightStore.js').createLightStore>} store
 * @param {ReturnType<typeof import('./lightSource.js').createLightSource>} lights
 * @param {{maxLights: number, culling: () => 'gpu' | 'cpu', alive: () => void, lost: () => boolean}} s
 */
export function createLightSide(store, lights, s) {
  const { maxLights, alive, lost } = s;
  const side = {
    /** Store capacity. */
    get maxLights() { alive(); return maxLights; },
    /** Lights currently shaded (indices 0 .. lightCount-1); assigning it is setLightCount(). */
    get lightCount() { alive(); return lights.count; },
    set lightCount(n) { side.setLightCount(n); },

    /** Lights 0..n-1 are shaded (n <= maxLights); the others keep their values for later. @param {number} n */
    setLightCount(n) { alive(); store.setCount(n); },

    /**
     * Set one light. Only changed lights are uploaded at the next update().
     * @param {number} i index < maxLights @param {import('./lights.js').LightSpec} light
     */
    setLight(i, light) { alive(); store.set(check.int('light index', i, 0, maxLights - 1), [light]); },

    /**
     * Set lights start.. from an array and, when start is 0, make their number the light count.
     * All are checked before any is written.
     * @param {import('./lights.js').LightSpec[]} list @param {number} [start]
     */
    setLights(list, start = 0) {
      alive();
      if (start === 0) store.replace(list);
      else store.set(start, list);
    },

    /** The light at index i as it was set (a copy), or null if none was. @param {number} i @returns {import('./lights.js').LightSpec | null} */
    getLight(i) { alive(); return store.get(i); },

    /**
     * Lights that live on the GPU: a texture in the store layout (README "GPU lights"), or a
     * buffer of LIGHT_FLOATS floats per light copied GPU-side into the store each update. null:
     * back to the CPU store. No per-light CPU work happens in either case. A buffer must hold
     * count lights (checked); a texture gets NEAREST min/mag filters set (texelFetch reads zeros
     * from an incomplete texture). They die with a lost context: hand new ones over in onRestored().
     * Ignored while the context is lost.
     * @param {{texture?: WebGLTexture, buffer?: WebGLBuffer, count: number} | null} src
     */
    useGpuLights(src) {
      alive();
      if (lost()) return;
      if (src !== null && s.culling() === 'cpu') throw new StateError('useGpuLights: culling is "cpu", which needs the lights on the CPU; setCulling("gpu") first');
      lights.use(src);
    },

    /**
     * Subtract `origin` from every light position before it reaches the GPU (float32). Render
     * your geometry relative to the same origin and pass the view matrix of the real camera.
     * @param {ArrayLike<number>} origin
     */
    setOrigin(origin) { alive(); store.setOrigin(origin); },
    /** The origin subtracted from light positions (a copy); see setOrigin(). @returns {[number, number, number]} */
    get origin() { alive(); return [...store.origin]; },

    /** The packed lights (LIGHT_FLOATS floats per light) in index order, a copy: for references and tests. */
    get packedLights() { alive(); return store.packedInIndexOrder(); },
    /**
     * Your index of the light in each place 0..lightCount-1 of the GPU's store (a copy): what the
     * chunk's light indices (ClCursor.light, CL_FOR_EACH_LIGHT's variable, clFetchLight, clShadeLightIndex) mean. Identity
     * with lightOrder 'given' or GPU lights.
     * @returns {Int32Array}
     */
    get lightSlots() {
      alive();
      const n = lights.count, order = lights.order, out = new Int32Array(n);
      for (let s = 0; s < n; s++) out[s] = lightInSlot(order, s);
      return out;
    },
  };
  return side;
}

/** @typedef {ReturnType<typeof createLightSide>} LightSide */
