// three.js PointLight / SpotLight objects as the module's light records, converted once (the
// adapter keeps no reference to them: moving a three.js light afterwards changes nothing until
// it is converted again with setLight / setLights). The conversion is what makes a clustered
// light look exactly like the three.js light (README "three.js"):
//   colour * intensity  -> radiance, as three.js's light colour uniform (physical units, r155+)
//   distance            -> range: three.js's window saturate(1 - (d/distance)^4)^2 is 0 from
//                          distance on, so the module's range cut drops only zeros
//   decay               -> must be 2 (the shader calls getDistanceAttenuation(d, range, 2))
//   angle, penumbra     -> outerConeAngle = angle, innerConeAngle = angle * (1 - penumbra):
//                          three.js's coneCos / penumbraCos; smoothstep(coneCos, penumbraCos, .)
//                          is 0 outside the outer cone, the bound the culling uses
//   world position, target -> position, direction (from the light towards its target)
// What a clustered light cannot do is rejected by name: shadows, light maps (cookies), no
// cut-off distance (distance 0 would put the light in every cluster).

import { show } from '../check.js';

/** @typedef {import('../lights.js').LightSpec} LightSpec */

/**
 * Is this a three.js light object (of any kind), rather than a light record?
 * @param {unknown} l
 */
export function isThreeLight(l) {
  return typeof l === 'object' && l !== null && /** @type {any} */ (l).isLight === true;
}

/**
 * @param {any} light @param {string} at
 */
function checkThreeLight(light, at) {
  const kind = light.type || 'Light';
  if (!light.isPointLight && !light.isSpotLight) {
    throw new TypeError(`${at} is a three.js ${kind}: only PointLight and SpotLight become clustered lights; keep it in the scene as a three.js light`);
  }
  if (light.castShadow) {
    throw new RangeError(`${at} (${kind}).castShadow=true: clustered lights cast no shadows; keep this light in the scene as a three.js light, or set castShadow false`);
  }
  if (light.isSpotLight && light.map) {
    throw new RangeError(`${at} (${kind}).map=${show(light.map)}: clustered lights take no light map; keep this light in the scene as a three.js light`);
  }
  if (light.decay !== 2) {
    throw new RangeError(`${at} (${kind}).decay=${show(light.decay)}, must be 2 (physically based inverse-square falloff, three.js's default)`);
  }
  if (!(typeof light.distance === 'number' && light.distance > 0 && Number.isFinite(light.distance))) {
    throw new RangeError(`${at} (${kind}).distance=${show(light.distance)}, must be a finite number > 0: a clustered light needs a cut-off ` +
      '(three.js distance 0 means none); rangeForIntensity(intensity, 1 / 256) from \'webgl-clustered-lights\' gives one where inverse-square falls below 1/256');
  }
}

/**
 * One three.js PointLight or SpotLight as a light record (LightSpec). Its world matrix (and a
 * spot's target's) is brought up to date first, as renderer.render() would.
 * @param {import('three').PointLight | import('three').SpotLight} light
 * @param {string} [at] how error messages name it
 * @returns {LightSpec}
 */
export function lightFromThree(light, at = 'light') {
  const l = /** @type {any} */ (light);
  checkThreeLight(l, at);
  l.updateWorldMatrix(true, false);
  const m = l.matrixWorld.elements;
  const position = [m[12], m[13], m[14]];
  const color = [l.color.r, l.color.g, l.color.b];
  if (!l.isSpotLight) return { type: 'point', position, color, intensity: l.intensity, range: l.distance };
  l.target.updateWorldMatrix(true, false);
  const t = l.target.matrixWorld.elements;
  const direction = [t[12] - m[12], t[13] - m[13], t[14] - m[14]];
  if (!(Math.hypot(direction[0], direction[1], direction[2]) > 0)) {
    throw new RangeError(`${at} (SpotLight): its target is at its own position [${position.join(', ')}], so it has no direction`);
  }
  const penumbra = l.penumbra;
  if (!(penumbra >= 0 && penumbra <= 1)) throw new RangeError(`${at} (SpotLight).penumbra=${show(penumbra)}, must be a number in [0, 1]`);
  return {
    type: 'spot', position, color, intensity: l.intensity, range: l.distance, direction,
    outerConeAngle: l.angle, innerConeAngle: l.angle * (1 - penumbra),
  };
}

/**
 * Light records from a list that may mix records and three.js lights (converted, checked).
 * @param {ReadonlyArray<LightSpec | import('three').PointLight | import('three').SpotLight>} list
 * @param {number} start index of the first (for messages)
 * @returns {LightSpec[]}
 */
export function toLightSpecs(list, start) {
  if (!Array.isArray(list)) throw new TypeError(`lights=${show(list)}, must be an array of light records or three.js PointLight / SpotLight objects`);
  return list.map((l, k) => (isThreeLight(l) ? lightFromThree(/** @type {any} */ (l), `light ${start + k}`) : /** @type {LightSpec} */ (l)));
}
