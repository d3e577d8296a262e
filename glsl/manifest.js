// The one module that imports GLSL as text (`?raw`: Vite and Vitest inline it; the built
// dist/ has it inlined). Everything else gets sources from here.
import bounds from './bounds.glsl?raw';
import boundsRecord from './boundsRecord.glsl?raw';
import brdf from './brdf.glsl?raw';
import clustered from './clustered.glsl?raw';
import common from './common.glsl?raw';
import compactFrag from './compact.frag?raw';
import compactCountFrag from './compactCount.frag?raw';
import compactVert from './compact.vert?raw';
import depthRowsFrag from './depthRows.frag?raw';
import depthTilesFrag from './depthTiles.frag?raw';
import discardFrag from './discard.frag?raw';
import fullscreenVert from './fullscreen.vert?raw';
import grid from './grid.glsl?raw';
import lightBoundsVert from './lightBounds.vert?raw';
import lightRasterVert from './lightRaster.vert?raw';
import levels from './levels.glsl?raw';
import lights from './lights.glsl?raw';
import maskQuad from './maskQuad.glsl?raw';
import masks from './masks.glsl?raw';
import occupancyFrag from './occupancy.frag?raw';
import records from './records.glsl?raw';
import selfTestVert from './selfTest.vert?raw';
import sliceLevelsFrag from './sliceLevels.frag?raw';
import sliceMaskFrag from './sliceMask.frag?raw';
import statsFrag from './stats.frag?raw';
import tests from './tests.glsl?raw';
import tiles from './tiles.glsl?raw';
import tileMaskFrag from './tileMask.frag?raw';

/** All GLSL sources by the name `#include` and the passes use. */
export const sources = Object.freeze({
  bounds, boundsRecord, brdf, clustered, common, grid, levels, lights, maskQuad, masks, records, tests, tiles,
  'depthRows.frag': depthRowsFrag, 'depthTiles.frag': depthTilesFrag,
  'compact.vert': compactVert, 'compact.frag': compactFrag, 'compactCount.frag': compactCountFrag, 'discard.frag': discardFrag, 'fullscreen.vert': fullscreenVert,
  'lightBounds.vert': lightBoundsVert, 'lightRaster.vert': lightRasterVert, 'occupancy.frag': occupancyFrag,
  'selfTest.vert': selfTestVert, 'sliceLevels.frag': sliceLevelsFrag, 'stats.frag': statsFrag, 'sliceMask.frag': sliceMaskFrag,
  'tileMask.frag': tileMaskFrag,
});
