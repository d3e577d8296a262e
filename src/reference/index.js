// webgl-clustered-lights/reference: the float64 reference of the culling and the shading, for
// tests and tools (README "The reference"): the grid, the light bounds, the exact culler and the
// list comparison, and the shading in float64. Re-exports only.

export {
  makeGrid, projectionParams, nearFarFromProjection, defaultSliceNear, sliceOfDepth, sliceDepthRange, fineSliceOfDepth,
  fineSliceDepthRange, tileClusters, plainTile, clusterSlices, REFINE, tileOfPixel, clusterIndex, clusterCoords, tileSlopes,
  slopeOfPixelX, slopeOfPixelY, pixelOfSlopeX, pixelOfSlopeY,
} from './grid.js';
export { axisSlopeBounds, lightBounds, spotSphere, tileCone, sphereMeetsCone, lightMeetsCluster } from './bounds.js';
export { viewLights, referenceCull, compareLists } from './culler.js';
export { shadeLight64, shadeAll64 } from './shading.js';
export { checkLight } from '../lights.js';
export * from './types.js';
