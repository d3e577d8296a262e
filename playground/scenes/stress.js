// "stress": lights of very different sizes (ranges 5 cm to 30 m, heavy-tailed), a dense knot of
// small lights round the origin that overflows cluster records, and the camera starting inside
// light volumes (fly with WASD into them: the near-plane and inside-the-light cases).

import { addBox, addGround, emptyMesh } from '../../scenes/geometry.js';
import { hue, lookFrom } from './util.js';

/** @type {import('./index.js').Scene} */
export const stress = {
  title: 'Stress: light sizes',
  about: 'ranges 0.05-30 m, a knot of small lights at the origin (overflow), camera inside lights',
  defaults: { lights: 2048, spots: 0.1, exposure: 0.6, cam: 'fly', ...lookFrom([3, 1.6, 7], [0, 0.8, 0]), fov: 70 },
  near: 0.05,
  far: 150,
  sky: [0.01, 0.01, 0.012],
  parts() {
    const ground = addGround(emptyMesh(), 160, 0, 16);
    const pillars = emptyMesh();
    for (let ix = -4; ix <= 4; ix++) for (let iz = -4; iz <= 4; iz++) {
      if (ix === 0 && iz === 0) continue;
      addBox(pillars, [ix * 12, 4, iz * 12], [1, 8, 1]);
    }
    addBox(pillars, [0, 0.5, 0], [1, 1, 1]); // a cube in the middle of the knot
    return [
      { mesh: ground, albedo: [0.5, 0.5, 0.5], roughness: 0.7, metallic: 0 },
      { mesh: pillars, albedo: [0.7, 0.72, 0.75], roughness: 0.35, metallic: 0.2 },
    ];
  },
  light(r, spot) {
    const knot = r() < 0.15;
    const u = r(), h = r(), a = r(), b = r(), c = r();
    const phase = 2 * Math.PI * r(), speed = 0.2 + 0.8 * r();
    // heavy tail: most lights are small, a few per cent reach tens of metres
    const range = knot ? 0.3 + 2.2 * u : 0.05 * Math.pow(600, u * u * u);
    const position = knot
      ? [3 * (a - 0.5), 0.1 + 2 * b, 3 * (c - 0.5)]
      : [120 * (a - 0.5), 0.05 + Math.min(range, 12) * b, 120 * (c - 0.5)];
    const intensity = 0.25 * range * range;
    const motion = [phase, knot ? 0.3 : Math.min(4, 0.5 * range), speed, knot ? 0 : Math.min(0.5 * range, position[1] * 0.5)];
    return spot
      ? { position: [position[0], position[1] + 0.5 * range, position[2]], direction: [a - 0.5, -1, b - 0.5], color: hue(h), intensity,
        range, outerConeAngle: 0.3 + 0.6 * c, innerConeAngle: 0.1, motion }
      : { position, color: hue(h), intensity, range, motion };
  },
};
