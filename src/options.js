// Options of createClusteredLighting: defaults in plain sight, unknown keys rejected by name,
// every value checked against its allowed range before any GL object exists.

import * as check from './check.js';
import { MAX_LIGHTS, maxCapacity } from '../passes/layout.js';

/**
 * Options of createClusteredLighting. Unknown keys are rejected.
 * @typedef {object} ClusteredLightingOptions
 * @property {number} [maxLights] capacity of the light store, 1..65536 (default 1024)
 * @property {number} [tileSize] tile edge in pixels, 1..4096 (default 32)
 * @property {number} [slices] depth slices, 1..1024 (default 24)
 * @property {number | null} [sliceNear] view depth where slice 0 ends; null: far/500 clamped to [near, 1000*near] (default null)
 * @property {number} [maxLightsPerCluster] record capacity, 1..`info.limits.maxLightsPerCluster`: the bound depends on the
 *   device (a record is written as one transform feedback output per 8 indices, so it must fit
 *   MAX_TRANSFORM_FEEDBACK_INTERLEAVED_COMPONENTS and MAX_VARYING_VECTORS; 238 in SwiftShader) (default 126).
 *   A cluster with more lights is still shaded with all of them (slower mask walk).
 * @property {'auto' | 'rgba8' | 'float'} [maskFormat] 'auto' picks float if its self-test passes, else rgba8 (default 'auto')
 * @property {boolean} [occupancy] build per-word occupancy so loops skip empty mask words (default true)
 * @property {boolean} [checkErrors] debugging: call gl.getError() after every pass and throw naming the pass.
 *   This waits for the GPU; leave it off outside tests (default false)
 * @property {boolean} [gpuTimers] time each pass with EXT_disjoint_timer_query_webgl2 where present; results
 *   arrive frames later in `gpuTimes` (polled, never waited for) (default false)
 * @property {'off' | 'behind' | 'range'} [depthCulling] use the scene's depth (camera.depth in update()): per-tile depth
 *   ranges cull lights and skip empty clusters, and the slicing adapts to the visible depths, all on the GPU.
 *   'behind' culls only what lies behind the opaque depth (transparent surfaces stay right); 'range' also what lies
 *   in front of it (only for shading opaque surfaces) (default 'off')
 * @property {number} [lodPixels] light level of detail, off by default: a light whose volume projects narrower than
 *   this many pixels is skipped (its few pixels lose its light). 0..4096 (default 0: off)
 * @property {'bindings' | 'all'} [preserveState] what update() gives back: 'bindings' restores every binding, enable,
 *   viewport, texture unit and unpack flag it touches and leaves blendFunc ONE/ZERO, blendEquation FUNC_ADD, colorMask
 *   all true and UNPACK_ROW_LENGTH 0 (the GL defaults: reading them back is a synchronous round trip in Chromium);
 *   'all' reads and restores those too, at that cost (default 'bindings')
 * @property {'gpu' | 'cpu'} [culling] 'gpu': the passes build the lists; 'cpu': the float64 reference culler
 *   builds them on the CPU and uploads them (the classic approach, for comparison; same shading) (default 'gpu')
 * @property {number} [memoryBudgetMB] the most GPU memory (MB of 2^20 bytes, `info.memory.total`) the module's structures
 *   may take: a resize() above it throws a RangeError that names the cost and the old size stays in use. > 0, or
 *   Infinity for no budget (default 256)
 */

/** Every option and its default (frozen). @type {Readonly<Required<ClusteredLightingOptions>>} */
export const DEFAULT_OPTIONS = Object.freeze({
  maxLights: 1024, tileSize: 32, slices: 24, sliceNear: null, maxLightsPerCluster: 126, maskFormat: 'auto', occupancy: true, checkErrors: false, gpuTimers: false, depthCulling: 'off', lodPixels: 0, preserveState: 'bindings', culling: 'gpu',
  memoryBudgetMB: 256,
});

/**
 * The device limits the options are checked against.
 * @typedef {{maxTf: number, maxVaryings: number}} DeviceLimits MAX_TRANSFORM_FEEDBACK_INTERLEAVED_COMPONENTS, MAX_VARYING_VECTORS
 */

/**
 * Check user options against DEFAULT_OPTIONS and the device's limits.
 * @param {ClusteredLightingOptions | undefined} options @param {DeviceLimits} limits
 */
export function parseOptions(options, limits) {
  const o = check.options('createClusteredLighting', options, DEFAULT_OPTIONS);
  if (o.sliceNear !== null) check.num('sliceNear', o.sliceNear, 0, Infinity, { minOpen: true });
  return {
    maxLights: check.int('maxLights', o.maxLights, 1, MAX_LIGHTS),
    tileSize: check.int('tileSize', o.tileSize, 1, 4096),
    slices: check.int('slices', o.slices, 1, 1024),
    sliceNear: o.sliceNear,
    capacity: capacityOption(o.maxLightsPerCluster, limits),
    maskFormat: check.oneOf('maskFormat', o.maskFormat, /** @type {const} */ (['auto', 'rgba8', 'float'])),
    occupancy: check.bool('occupancy', o.occupancy),
    checkErrors: check.bool('checkErrors', o.checkErrors),
    gpuTimers: check.bool('gpuTimers', o.gpuTimers),
    culling: check.oneOf('culling', o.culling, /** @type {const} */ (['gpu', 'cpu'])),
    lodPixels: check.int('lodPixels', o.lodPixels, 0, 4096),
    preserveAll: check.oneOf('preserveState', o.preserveState, /** @type {const} */ (['bindings', 'all'])) === 'all',
    depthCulling: check.oneOf('depthCulling', o.depthCulling, /** @type {const} */ (['off', 'behind', 'range'])),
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
 * The largest maxLightsPerCluster a device can build. The compact pass writes a record as one
 * uvec4 output per record texel, all captured by transform feedback: they must fit the
 * interleaved components, and the vertex outputs, which drivers pack into MAX_VARYING_VECTORS
 * slots with one more taken by gl_PointSize (measured in SwiftShader: 31 slots hold 30 texels).
 * @param {DeviceLimits} limits
 */
export function capacityBound(limits) {
  return maxCapacity(Math.min(limits.maxTf, 4 * (limits.maxVaryings - 1)));
}

/**
 * maxLightsPerCluster: its bound is the device's, so the message says where it comes from.
 * @param {unknown} v @param {DeviceLimits} limits
 */
function capacityOption(v, limits) {
  const max = capacityBound(limits);
  if (typeof v !== 'number' || !Number.isInteger(v) || v < 1 || v > max) {
    throw new RangeError(`maxLightsPerCluster=${check.show(v)}, must be an integer in 1..${max} (this device: ` +
      `MAX_TRANSFORM_FEEDBACK_INTERLEAVED_COMPONENTS=${limits.maxTf}, MAX_VARYING_VECTORS=${limits.maxVaryings}; info.limits.maxLightsPerCluster)`);
  }
  return v;
}
