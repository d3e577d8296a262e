// The memory budget (option memoryBudgetMB). A grid's GPU structures grow with the viewport,
// and a careless resize (an 8192 x 8192 canvas) would otherwise allocate most of a GPU's memory
// without a word. A resize() over the budget is refused before anything is allocated; the message
// names the cost (the numbers of info.memory), its largest parts and what shrinks them.

import { memoryOf } from '../passes/layout.js';
import { MB } from './options.js';

/** Each structure of info.memory: its name in messages, and which options shrink it. */
const PARTS = Object.freeze({
  records: ['cluster records', 'a larger tileSize, fewer slices or a smaller maxLightsPerCluster'],
  tileMask: ['tile masks', 'a larger tileSize or fewer maxLights'],
  sliceMask: ['slice masks', 'fewer slices or fewer maxLights'],
  occupancy: ['occupancy', 'a larger tileSize or occupancy: false'],
  tiles: ['tile depth ranges', 'a larger tileSize or depthCulling: "off"'],
  lightStore: ['light store', 'fewer maxLights'],
  bounds: ['light bounds', 'fewer maxLights'],
});

/** @param {number} bytes */
const mb = (bytes) => `${(bytes / MB).toFixed(1)} MB`;

/**
 * The memory of a layout, or a RangeError when it exceeds the budget.
 * @param {import('../passes/layout.js').Layout} layout @param {import('../passes/layout.js').MaskFormatInfo} mask
 * @param {boolean} occupancy @param {boolean} depthCulling @param {number} budget bytes (Infinity: none)
 * @param {number} width @param {number} height @param {number} tileSize the grid's (automatic tile sizes are named in the message)
 */
export function checkBudget(layout, mask, occupancy, depthCulling, budget, width, height, tileSize) {
  const m = memoryOf(layout, mask, occupancy, depthCulling);
  if (m.total <= budget) return m;
  const parts = /** @type {(keyof typeof PARTS)[]} */ (Object.keys(PARTS)).sort((a, b) => m[b] - m[a]);
  const largest = parts.slice(0, 2).map((k) => `${PARTS[k][0]} ${mb(m[k])}`).join(', ');
  const grid = `${layout.tiles} tiles of ${tileSize} px, ${layout.slices} slices, ${layout.capacity} lights per cluster`;
  throw new RangeError(`resize(${width}, ${height}): the GPU structures would take ${mb(m.total)} (${grid}; ${largest}), more than memoryBudgetMB=${budget / MB}; ` +
    `use ${PARTS[parts[0]][1]}, or create with a larger memoryBudgetMB (info.memory lists every structure)`);
}
