// "plaza": the benchmark's plaza (docs/plaza.md) as a city block at night: a 100 x 100 m
// ground, 12 x 12 buildings 1-5 m tall, thousands of coloured lights drifting between them.

import { addBox, addGround, emptyMesh } from '../../scenes/geometry.js';
import { plazaBoxes } from '../../scenes/plaza.js';
import { hue, lookFrom } from './util.js';

/** @type {import('./index.js').Scene} */
export const plaza = {
  title: 'Plaza at night',
  about: '100 x 100 m block, 144 buildings, coloured lights drifting at 0.5-3 m',
  defaults: { lights: 2048, spots: 0, exposure: 1.5, cam: 'orbit', ...lookFrom([0, 12, 40], [0, 0, 0]), fov: 60 },
  near: 0.1,
  far: 200,
  sky: [0.012, 0.016, 0.04],
  parts() {
    const ground = addGround(emptyMesh(), 100, 0, 10);
    const buildings = emptyMesh();
    for (const b of plazaBoxes()) addBox(buildings, b.center, b.size);
    return [
      { mesh: ground, albedo: [0.35, 0.35, 0.38], roughness: 0.8, metallic: 0 },
      { mesh: buildings, albedo: [0.8, 0.8, 0.8], roughness: 0.6, metallic: 0 },
    ];
  },
  light(r, spot) {
    const x = -50 + 100 * r(), z = -50 + 100 * r(), y = 0.5 + 2.5 * r(), h = r();
    const phase = 2 * Math.PI * r(), radius = 0.5 + 2 * r(), speed = 0.2 + 0.8 * r(), tilt = r() - 0.5, outer = 0.35 + 0.45 * r();
    return spot
      ? { position: [x, y + 2, z], color: hue(h), intensity: 3, range: 6, direction: [tilt, -1, 0.5 * tilt], outerConeAngle: outer,
        innerConeAngle: 0.5 * outer, motion: [phase, radius, speed, 0] }
      : { position: [x, y, z], color: hue(h), intensity: 1, range: 4, motion: [phase, radius, speed, Math.min(0.4, y - 0.2)] };
  },
};
