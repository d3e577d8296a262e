// The types of the reference entry (webgl-clustered-lights/reference) that an application or a
// test writes down, by name; src/reference/index.js re-exports this module with `export *`.

/** A resolved grid (makeGrid): viewport, tiles, slices, slicing and projection. @typedef {import('./grid.js').Grid} Grid */
/** The projection parameters the culling reads (projectionParams). @typedef {import('./grid.js').ProjectionParams} ProjectionParams */
/** The clusters of one tile: the depths its lists serve, fine slices, level, count (tileClusters, readDepthBounds). @typedef {import('./grid.js').TileClusters} TileClusters */
/** A light in view space as the culling sees it (viewLights). @typedef {import('./bounds.js').ViewLight} ViewLight */
/** A surface point for shadeLight64 / shadeAll64. @typedef {import('./shading.js').Surface64} Surface64 */
/** What referenceCull returns: per-cluster counts and ascending lists. @typedef {ReturnType<typeof import('./culler.js').referenceCull>} ReferenceLists */
/** What compareLists returns: false negatives, extra pairs, order violations, examples. @typedef {ReturnType<typeof import('./culler.js').compareLists>} ListComparison */

export {};
