// "glass": transparency. Rows of tinted glass panes and a glass pavilion among opaque pillars,
// lights moving in front of and behind them. The panes are drawn after the opaque geometry,
// sorted back to front and blended, shaded by the same chunk from the same cluster lists.

import { addBox, addGround, addWall, emptyMesh } from '../../scenes/geometry.js';
import { hue, lookFrom } from './util.js';

const TINTS = [[0.6, 0.85, 1], [0.7, 1, 0.75], [1, 0.8, 0.6], [0.9, 0.75, 1]];

/** @type {import('./index.js').Scene} */
export const glass = {
  title: 'Glass (transparency)',
  about: 'tinted panes and a glass pavilion, blended, lit from the same cluster lists',
  defaults: { lights: 1024, spots: 0.15, exposure: 1.5, cam: 'orbit', ...lookFrom([9, 3.2, 17], [0, 1.4, 0]), fov: 60 },
  near: 0.1,
  far: 150,
  sky: [0.02, 0.02, 0.035],
  parts() {
    /** @type {import('./index.js').Part[]} */
    const parts = [{ mesh: addGround(emptyMesh(), 60, 0, 12), albedo: [0.3, 0.3, 0.32], roughness: 0.35, metallic: 0 }];
    const pillars = emptyMesh();
    for (let i = -3; i <= 3; i++) for (const z of [-9, 9]) addBox(pillars, [i * 6, 2, z], [0.6, 4, 0.6]);
    parts.push({ mesh: pillars, albedo: [0.75, 0.7, 0.65], roughness: 0.5, metallic: 0 });
    const frames = emptyMesh();
    let k = 0;
    for (const z of [-6, 0, 6]) for (let i = -2; i <= 2; i++) {
      const c = [i * 6 + (z === 0 ? 3 : 0), 1.5, z];
      parts.push({ mesh: addWall(emptyMesh(), c, 4, 3, [0, 0, 1]), albedo: TINTS[k++ % 4], roughness: 0.08, metallic: 0, alpha: 0.35, centre: c });
      for (const dx of [-2.05, 2.05]) addBox(frames, [c[0] + dx, 1.5, z], [0.1, 3, 0.12]);
      addBox(frames, [c[0], 3.05, z], [4.2, 0.1, 0.12]);
    }
    parts.push({ mesh: frames, albedo: [0.15, 0.15, 0.17], roughness: 0.3, metallic: 1 });
    // the pavilion: four glass walls and a glass roof, 6 x 3 x 6 m at x = 16
    const P = [16, 1.5, 0];
    for (const [dx, dz, n] of [[0, 3, [0, 0, 1]], [0, -3, [0, 0, -1]], [3, 0, [1, 0, 0]], [-3, 0, [-1, 0, 0]]]) {
      const c = [P[0] + /** @type {number} */ (dx), P[1], P[2] + /** @type {number} */ (dz)];
      parts.push({ mesh: addWall(emptyMesh(), c, 6, 3, /** @type {number[]} */ (n)), albedo: [0.8, 0.9, 1], roughness: 0.05, metallic: 0, alpha: 0.25, centre: c });
    }
    const roof = addGround(emptyMesh(), 6, 3, 1).position.map((v, i) => (i % 3 === 0 ? v + P[0] : v));
    parts.push({ mesh: { position: roof, normal: roof.map((_, i) => (i % 3 === 1 ? 1 : 0)) }, albedo: [0.8, 0.9, 1], roughness: 0.05, metallic: 0, alpha: 0.25, centre: [P[0], 3, P[2]] });
    return parts;
  },
  light(r, spot) {
    const x = -25 + 50 * r(), z = -15 + 30 * r(), y = 0.4 + 3 * r(), h = r();
    const phase = 2 * Math.PI * r(), radius = 1 + 3 * r(), speed = 0.2 + 0.6 * r(), outer = 0.4 + 0.4 * r();
    return spot
      ? { position: [x, 4, z], direction: [0.3 * (h - 0.5), -1, 0], color: hue(h), intensity: 4, range: 7, outerConeAngle: outer,
        innerConeAngle: 0.5 * outer, motion: [phase, radius, speed, 0] }
      : { position: [x, y, z], color: hue(h), intensity: 1.5, range: 4.5, motion: [phase, radius, speed, Math.min(0.3, y - 0.1)] };
  },
};
