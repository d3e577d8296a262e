// webgl-clustered-lights: GPU-only clustered lighting for WebGL2. Public API.

export { createClusteredLighting } from './clusteredLighting.js';
export { DEFAULT_OPTIONS } from './options.js';
export { ShaderError, CapabilityError, StateError } from './errors.js';
export { rangeForIntensity, checkLight, packLight, POINT_MARK } from './lights.js';
export { MAX_LIGHTS, LIGHTS_PER_ROW, LIGHT_FLOATS } from './layout.js';
export {
  makeGrid, projectionParams, nearFarFromProjection, defaultSliceNear, sliceOfDepth, sliceDepthRange,
  tileOfPixel, clusterIndex, clusterCoords, tileSlopes, slopeOfPixelX, slopeOfPixelY, pixelOfSlopeX, pixelOfSlopeY,
} from './grid.js';
export { axisSlopeBounds, lightBounds, spotSphere, tileCone, sphereMeetsCone, lightMeetsCluster } from './bounds.js';
export { viewLights, referenceCull, compareLists, tileDepthRange } from './reference.js';
export { mulberry32 } from './selfTest.js';
export { shadeLight64, shadeAll64 } from './shadeReference.js';
