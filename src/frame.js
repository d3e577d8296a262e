// Per-frame uniform values, filled once per update() from the grid, the layout and the light count.

/**
 * @param {import('./gl/uniforms.js').FrameUniforms} u
 * @param {import('./grid.js').Grid} g @param {import('./layout.js').Layout} L
 * @param {ArrayLike<number>} view world (relative to the origin) to view, column-major
 * @param {number} count
 */
export function fillFrame(u, g, L, view, count) {
  u.clGrid.set([g.tilesX, g.tilesY, g.slices, g.tileSize]);
  u.clScreen.set([g.width, g.height, g.near, g.far]);
  u.clSlicing.set([g.sliceNear, g.sliceScale, Math.log2(g.sliceNear), 0]);
  u.clProj.set([g.proj.p00, g.proj.p11, g.proj.p02, g.proj.p12]);
  u.clView.set(view);
  const words = Math.ceil(count / L.bitsPerTexel);
  u.clCounts.set([count, words, Math.ceil(words / 32), 0]);
  u.clMaskLayout.set([L.tileMask.perRow, L.sliceMask.perRow, L.tileOcc.perRow, L.sliceOcc.perRow]);
  u.clRecordLayout.set([L.recordsPerRow, 0, 0, 0]);
}
