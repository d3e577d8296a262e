// webgl-clustered-lights/three: the three.js integration (README "three.js"), a third entry.
// three.js (r187) is an optional peer dependency: only this entry imports it.

export { ClusteredLights, DEFAULT_THREE_OPTIONS, THREE_REVISION } from './clusteredLights.js';
export { lightFromThree } from './threeLights.js';
export { rangeForIntensity } from '../lights.js';

// Types only (no runtime code): what the adapter's methods take and give.
/** @typedef {import('./clusteredLights.js').ClusteredLightsOptions} ClusteredLightsOptions */
/** @typedef {import('./clusteredLights.js').LightSpec} LightSpec */
/** @typedef {import('./clusteredLights.js').AnyLight} AnyLight */
/** @typedef {import('./clusteredLights.js').ClusteredLighting} ClusteredLighting */
