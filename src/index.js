// webgl-clustered-lights: GPU-only clustered lighting for WebGL2. The public API, re-exported
// (README "API"); the float64 reference lives in the second entry, webgl-clustered-lights/reference.

export { createClusteredLighting } from './clusteredLighting.js';
export { DEFAULT_OPTIONS } from './options.js';
export { ShaderError, CapabilityError, StateError } from '../gl/errors.js';
export { rangeForIntensity, packLights } from './lights.js';
export { LIGHT_FLOATS, LIGHT_TEXELS, LIGHTS_PER_ROW, MAX_LIGHTS, POINT_MARK } from '../passes/layout.js';
export * from './types.js';
