// Light descriptions: checking, and packing into the store's GPU format (glsl/lights.glsl,
// passes/layout.js LIGHT_TEXELS): this is the one place that writes that layout.

import * as check from './check.js';
import { LIGHT_FIELD as F, LIGHT_FLOATS, POINT_MARK } from '../passes/layout.js';

/**
 * A light as the application describes it. Angles follow glTF KHR_lights_punctual: half-angles
 * from the spot axis, in radians, 0 <= innerConeAngle <= outerConeAngle <= PI/2.
 * @typedef {object} LightSpec
 * @property {'point' | 'spot'} [type] default 'point'
 * @property {ArrayLike<number>} position world position (metres or any unit; range uses the same)
 * @property {ArrayLike<number>} [color] linear RGB, each >= 0, default [1, 1, 1]
 * @property {number} [intensity] >= 0, default 1 (multiplies color)
 * @property {number} range > 0: the light contributes exactly 0 at distance >= range
 * @property {ArrayLike<number>} [direction] spots: the axis (any non-zero length), default [0, -1, 0]
 * @property {number} [innerConeAngle] spots: full intensity inside, default 0
 * @property {number} [outerConeAngle] spots: zero outside, default PI/4
 */

const DEFAULTS = {
  type: 'point', position: undefined, color: [1, 1, 1], intensity: 1, range: undefined,
  direction: [0, -1, 0], innerConeAngle: 0, outerConeAngle: Math.PI / 4,
};

export { POINT_MARK };

/**
 * Check one light. Throws a TypeError/RangeError that names the light, the field and the value.
 * @param {number} i light index (for messages) @param {LightSpec} spec
 */
export function checkLight(i, spec) {
  const at = `light ${i}`;
  const o = check.options(at, spec, /** @type {any} */ (DEFAULTS));
  const type = check.oneOf(`${at}.type`, o.type, /** @type {const} */ (['point', 'spot']));
  if (o.position === undefined) throw new TypeError(`${at}.position is missing, must be an array of 3 finite numbers`);
  const position = check.vec(`${at}.position`, o.position, 3);
  const color = check.vec(`${at}.color`, o.color, 3);
  for (let k = 0; k < 3; k++) check.num(`${at}.color[${k}]`, color[k], 0);
  const intensity = check.num(`${at}.intensity`, o.intensity, 0);
  if (o.range === undefined) throw new TypeError(`${at}.range is missing, must be a finite number > 0`);
  // An infinite range would reach every cluster, and the bounds are float32: it is refused, by name.
  if (o.range === Infinity) throw new RangeError(`${at}.range=Infinity, must be a finite number > 0 (a light is culled by its range; rangeForIntensity(intensity, eps) gives one)`);
  const range = check.num(`${at}.range`, o.range, 0, Infinity, { minOpen: true });
  let direction = [0, 0, 0], inner = 0, outer = 0;
  if (type === 'spot') {
    const d = check.vec(`${at}.direction`, o.direction, 3);
    const len = Math.hypot(d[0], d[1], d[2]);
    if (!(len > 0) || !Number.isFinite(len)) throw new RangeError(`${at}.direction=[${Array.from(d).join(', ')}], must have a finite non-zero length`);
    direction = [d[0] / len, d[1] / len, d[2] / len];
    outer = check.num(`${at}.outerConeAngle`, o.outerConeAngle, 0, Math.PI / 2, { minOpen: true });
    inner = check.num(`${at}.innerConeAngle`, o.innerConeAngle, 0, outer);
  }
  return { type, position: [position[0], position[1], position[2]], color: [color[0], color[1], color[2]], intensity, range, direction, inner, outer };
}

/**
 * Write a checked light into the packed store format at light slot `i`.
 * @param {Float32Array} out @param {number} i @param {ReturnType<typeof checkLight>} l
 * @param {ArrayLike<number>} origin subtracted from the position (camera-relative worlds)
 */
export function packLight(out, i, l, origin) {
  const o = i * LIGHT_FLOATS;
  for (let k = 0; k < 3; k++) {
    out[o + F.position + k] = l.position[k] - origin[k];
    out[o + F.radiance + k] = l.color[k] * l.intensity;
    out[o + F.direction + k] = l.direction[k];
  }
  out[o + F.range] = l.range;
  out[o + F.cosOuter] = l.type === 'spot' ? Math.cos(l.outer) : POINT_MARK;
  out[o + F.cosInner] = l.type === 'spot' ? Math.cos(l.inner) : POINT_MARK;
}

/**
 * Range at which a light of `intensity` falls to `eps` under inverse-square falloff:
 * range = sqrt(intensity / eps). The windowed falloff then differs from 1/d^2 by about 1.09*eps at most.
 * @param {number} intensity @param {number} eps
 */
export function rangeForIntensity(intensity, eps) {
  check.num('intensity', intensity, 0, Infinity, { minOpen: true });
  check.num('eps', eps, 0, Infinity, { minOpen: true });
  return Math.sqrt(intensity / eps);
}

/**
 * Pack lights into the store layout (LIGHT_FLOATS floats per light, README "Lights that live on
 * the GPU"): the data an application uploads into its own texture or buffer for useGpuLights().
 * Every light is checked first, so a bad one throws and nothing is written.
 * @param {LightSpec[]} lights @param {Float32Array} [out] at least
 *   (start + lights.length) * LIGHT_FLOATS floats; a new array when omitted
 * @param {{start?: number, origin?: ArrayLike<number>}} [opt] first slot; origin subtracted from positions
 * @returns {Float32Array}
 */
export function packLights(lights, out, opt) {
  if (!Array.isArray(lights)) throw new TypeError(`lights=${check.show(lights)}, must be an array of light objects`);
  const { start, origin } = check.options('packLights', opt, { start: 0, origin: [0, 0, 0] });
  check.int('packLights start', start, 0, Number.MAX_SAFE_INTEGER);
  const o = check.vec('packLights origin', origin, 3);
  const checked = lights.map((l, k) => checkLight(start + k, l));
  const need = (start + lights.length) * LIGHT_FLOATS;
  const dst = out ?? new Float32Array(need);
  if (!(dst instanceof Float32Array) || dst.length < need) {
    throw new RangeError(`packLights out=${check.show(dst)}, must be a Float32Array of at least ${need} floats (${start + lights.length} lights)`);
  }
  checked.forEach((l, k) => packLight(dst, start + k, l, o));
  return dst;
}

