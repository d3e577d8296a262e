// Options of createClusteredLighting: defaults in plain sight, unknown keys rejected by name,
// every value checked against its allowed range before any GL object exists.

import * as check from './check.js';
import { MAX_LIGHTS, maxCapacity } from '../passes/layout.js';

/**
 * Options of createClusteredLighting. Unknown keys are rejected.
 * @typedef {object} ClusteredLightingOptions
 * @property {number} [maxLights] capacity of the light store, 1..65536 (default 1024)
 * @property {number | 'auto'} [tileSize] tile edge in pixels, 1..4096; 'auto': picked from the viewport and then from how many
 *   lights the clusters hold (src/adaptive.js) (default 'auto')
 * @property {number | 'auto'} [slices] clusters per tile: the depth slices of the plain grid, 1..1024; depth-aware culling
 *   refines each into up to 4; 'auto': 64, 32 while the automatic tiles are doubled for sparse lights (src/adaptive.js)
 *   (default 'auto')
 * @property {number | null} [sliceNear] view depth where slice 0 ends; null: far/500 clamped to [near, 1000*near] (default null)
 * @property {number | 'auto'} [maxLightsPerCluster] record capacity, 1..`info.limits.maxLightsPerCluster` (4 ×
 *   MAX_ARRAY_TEXTURE_LAYERS − 3: at least 1,021 on every WebGL2 device); 'auto': 29 (one compaction pass), grown to hold
 *   the fullest cluster a few frames after it overflows and shrunk when the clusters stay far below it (default 'auto').
 *   A cluster with more lights is still shaded with all of them (a slower mask walk).
 * @property {'auto' | 'rgba8' | 'float'} [maskFormat] 'auto' picks float if its self-test passes, else rgba8 (default 'auto')
 * @property {boolean} [occupancy] build per-word occupancy so loops skip empty mask words (default true)
 * @property {boolean} [checkErrors] debugging: call gl.getError() after every pass and throw naming the pass.
 *   This waits for the GPU; leave it off outside tests (default false)
 * @property {boolean | 'finish'} [gpuTimers] true: time each pass with EXT_disjoint_timer_query_webgl2 where present;
 *   results arrive frames later in `gpuTimes` (polled, never waited for). 'finish': profiling in any browser, each
 *   pass bracketed by gl.finish() and timed on the clock (stalls every pass: perturbs what it measures) (default false)
 * @property {'auto' | 'off' | 'behind' | 'range'} [depthCulling] use the scene's depth when update() gets one (camera.depth):
 *   each tile's lists then serve only the depths its geometry shows, in clusters up to 4 times finer, and tiles and
 *   clusters without geometry cost nothing. Exact for every surface: a fragment outside its tile's depths (a transparent
 *   one in front, say) walks the masks instead. 'auto' and 'range': the depths of the geometry; 'behind': everything in
 *   front of the farthest too (cheaper where much transparency lies in front, tighter nowhere); 'off': camera.depth is
 *   refused (default 'auto')
 * @property {number} [lodPixels] light level of detail, off by default: a light whose volume projects narrower than
 *   this many pixels is skipped (its few pixels lose its light). 0..4096 (default 0: off)
 * @property {'bindings' | 'all'} [preserveState] what update() gives back: 'bindings' restores every binding, enable,
 *   viewport, texture unit and unpack flag it touches and leaves blendFunc ONE/ZERO, blendEquation FUNC_ADD, colorMask
 *   all true and UNPACK_ROW_LENGTH 0 (the GL defaults: reading them back is a synchronous round trip in Chromium),
 *   and depthPrepass() leaves depthMask true, depthFunc LESS and clearDepth 1 (GREATER and 0 when reversed);
 *   'all' reads and restores those too, at that cost (default 'bindings')
 * @property {'gpu' | 'cpu'} [culling] 'gpu': the passes build the lists; 'cpu': the float64 reference culler
 *   builds them on the CPU and uploads them (the classic approach, for comparison; same shading) (default 'gpu')
 * @property {'spatial' | 'given'} [lightOrder] the order the light store keeps the lights in on the GPU. 'spatial': along a
 *   Z-order curve through their positions, made again when the lights are replaced (setLights from 0), when the count
 *   drops below the lights sorted last, or when more than a quarter of the shaded lights were added since (compaction
 *   walks far fewer mask words: 1.8x-2.3x faster at 4,096-65,536 random lights); your indices stay yours everywhere in
 *   the API, and in the chunk `ClCursor.light` (and CL_FOR_EACH_LIGHT's variable) is the light's slot (for clFetchLight; `lightSlots` maps slots to your
 *   indices). 'given': slot = your index, in the chunk too (default 'spatial')
 * @property {number} [memoryBudgetMB] the most GPU memory (MB of 2^20 bytes, `info.memory.total`) the module's structures
 *   may take: a resize() above it throws a RangeError that names the cost and the old size stays in use. > 0, or
 *   Infinity for no budget (default 256)
 */

/** Every option and its default (frozen). @type {Readonly<Required<ClusteredLightingOptions>>} */
export const DEFAULT_OPTIONS = Object.freeze({
  maxLights: 1024, tileSize: 'auto', slices: 'auto', sliceNear: null, maxLightsPerCluster: 'auto', maskFormat: 'auto', occupancy: true, checkErrors: false, gpuTimers: false, depthCulling: 'auto', lodPixels: 0, preserveState: 'bindings', culling: 'gpu',
  lightOrder: 'spatial', memoryBudgetMB: 256,
});

/** @param {unknown} v @returns {boolean | 'finish'} */
function timersOption(v) {
  if (v === true || v === false || v === 'finish') return v;
  throw new TypeError(`gpuTimers=${check.show(v)}, must be true, false or "finish"`);
}

/**
 * Check user options against DEFAULT_OPTIONS and the device's limit on record layers.
 * @param {ClusteredLightingOptions | undefined} options @param {number} maxLayers MAX_ARRAY_TEXTURE_LAYERS
 */
export function parseOptions(options, maxLayers) {
  const o = check.options('createClusteredLighting', options, DEFAULT_OPTIONS);
  if (o.sliceNear !== null) check.num('sliceNear', o.sliceNear, 0, Infinity, { minOpen: true });
  return {
    maxLights: check.int('maxLights', o.maxLights, 1, MAX_LIGHTS),
    tileSize: check.intOrAuto('tileSize', o.tileSize, 1, 4096),
    slices: check.intOrAuto('slices', o.slices, 1, 1024),
    sliceNear: o.sliceNear,
    capacity: o.maxLightsPerCluster === 'auto' ? /** @type {const} */ ('auto') : capacityOption(o.maxLightsPerCluster, maxLayers),
    maskFormat: check.oneOf('maskFormat', o.maskFormat, /** @type {const} */ (['auto', 'rgba8', 'float'])),
    occupancy: check.bool('occupancy', o.occupancy),
    checkErrors: check.bool('checkErrors', o.checkErrors),
    gpuTimers: timersOption(o.gpuTimers),
    culling: check.oneOf('culling', o.culling, /** @type {const} */ (['gpu', 'cpu'])),
    lodPixels: check.int('lodPixels', o.lodPixels, 0, 4096),
    preserveAll: check.oneOf('preserveState', o.preserveState, /** @type {const} */ (['bindings', 'all'])) === 'all',
    depthCulling: check.oneOf('depthCulling', o.depthCulling, /** @type {const} */ (['auto', 'off', 'behind', 'range'])),
    lightOrder: check.oneOf('lightOrder', o.lightOrder, /** @type {const} */ (['spatial', 'given'])),
    memoryBudget: budgetOption(o.memoryBudgetMB) * MB,
  };
}

/** Bytes in the MB of memoryBudgetMB and of the memory messages. */
export const MB = 2 ** 20;

/** memoryBudgetMB: a number > 0, Infinity included (no budget). @param {unknown} v */
function budgetOption(v) {
  if (typeof v !== 'number' || !(v > 0)) throw new RangeError(`memoryBudgetMB=${check.show(v)}, must be a number > 0 (Infinity: no budget)`);
  return v;
}

/**
 * maxLightsPerCluster: its bound is the device's (a record is one layer of an array texture per
 * 4 entries, after a 3-entry header), so the message says where it comes from.
 * @param {unknown} v @param {number} maxLayers MAX_ARRAY_TEXTURE_LAYERS
 */
function capacityOption(v, maxLayers) {
  const max = maxCapacity(maxLayers);
  if (typeof v !== 'number' || !Number.isInteger(v) || v < 1 || v > max) {
    throw new RangeError(`maxLightsPerCluster=${check.show(v)}, must be an integer in 1..${max} or "auto" (this device: ` +
      `MAX_ARRAY_TEXTURE_LAYERS=${maxLayers}; info.limits.maxLightsPerCluster)`);
  }
  return v;
}
