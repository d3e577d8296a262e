// The cross-engine scene suite: a dozen small, deterministic scenes that every engine renders
// twice (clustered and brute force) and culls once (GPU lists read back). Each scene is data
// plus lazy builders, so Node can list the names without building anything, and the engine
// page (test/engines/page) builds them from the library's published dist/.
//
// Coverage asked for by issue 6: point and spot lights, overflow clusters (more lights than a
// record holds, shaded by the mask walk), the camera inside lights, transparency (blended
// layers read the same lists), both mask formats ('float' and 'rgba8'); plus lights behind
// the camera and across the near plane, a seeded random scene, and an odd grid.

import { mulberry32 } from '../../scenes/random.js';
import { addBox, addGround, addWall, emptyMesh } from '../../scenes/geometry.js';
import { plazaLights, plazaMesh, hue } from '../../scenes/plaza.js';
import { randomScene } from '../helpers/scenes.js';

/**
 * @typedef {object} Layer one mesh of a scene, drawn in array order
 * @property {() => import('../../scenes/geometry.js').MeshArrays} mesh
 * @property {number} [alpha] below 1: drawn blended (SRC_ALPHA, ONE_MINUS_SRC_ALPHA), no depth write
 * @property {number[]} [albedo] @property {number} [roughness] @property {number} [metallic]
 *
 * @typedef {object} SceneSpec
 * @property {number} width @property {number} height
 * @property {Record<string, any>} options createClusteredLighting options (checkErrors is added by the page)
 * @property {{eye: number[], target: number[], fovY?: number, near?: number, far?: number}} camera
 * @property {import('../../src/lights.js').LightSpec[]} lights
 * @property {Layer[]} layers
 * @property {number} [exposure]
 * @property {boolean} [expectOverflow] the scene must overflow at least one cluster record
 * @property {boolean} [depthPrepass] the page runs cl.depthPrepass over the opaque layers and gives update() that
 *   depth: depth-aware culling, and fragments hidden behind the depth of their pixel skipped (skipHidden)
 *
 * @typedef {{name: string, about: string, build?: () => SceneSpec,
 *            three?: {width: number, height: number, options: Record<string, any>}}} Scene
 *   build: a scene of the library's own renderer (page/main.js); three: a three.js scene through the
 *   adapter, webgl-clustered-lights/three (page/three.js), also checked against three.js's forward image
 */

/** A room around `c`: floor, four inward-facing walls and a few boxes. */
function room(c, half, height) {
  const m = addGround(emptyMesh(), 2 * half, c[1] - 1.6, 8);
  const y = c[1] - 1.6 + height / 2;
  addWall(m, [c[0], y, c[2] - half], 2 * half, height, [0, 0, 1]);
  addWall(m, [c[0], y, c[2] + half], 2 * half, height, [0, 0, -1]);
  addWall(m, [c[0] - half, y, c[2]], 2 * half, height, [1, 0, 0]);
  addWall(m, [c[0] + half, y, c[2]], 2 * half, height, [-1, 0, 0]);
  for (const [dx, dz] of [[-3, -4], [2.5, -6], [0.5, -2.5], [-1.5, 3]]) addBox(m, [c[0] + dx, c[1] - 1.1, c[2] + dz], [1, 1, 1]);
  return m;
}

/** Ground and a row of boxes, for the spot and transparency scenes. */
function yard() {
  const m = addGround(emptyMesh(), 40, 0, 8);
  for (let i = 0; i < 5; i++) addBox(m, [-8 + 4 * i, (1 + (i % 3)) / 2, -3 + (i % 2) * 4], [1.6, 1 + (i % 3), 1.6]);
  return m;
}

/** @param {number} seed @param {number} n @param {{down?: number}} [o] */
function spots(seed, n, o = {}) {
  const r = mulberry32(seed);
  const out = [];
  for (let i = 0; i < n; i++) {
    const tilt = (o.down ?? 0.6) * r(), a = 2 * Math.PI * r();
    const dir = [Math.sin(tilt) * Math.cos(a), -Math.cos(tilt), Math.sin(tilt) * Math.sin(a)];
    const outer = (8 + 52 * r()) * Math.PI / 180;
    out.push({
      type: /** @type {const} */ ('spot'), position: [-15 + 30 * r(), 2 + 4 * r(), -12 + 20 * r()], direction: dir,
      color: hue(r()), intensity: 6 + 10 * r(), range: 5 + 6 * r(), outerConeAngle: outer, innerConeAngle: outer * r(),
    });
  }
  return out;
}

/** 600 lights within half a metre of `c`: one cluster holds all of them. */
function crowd(c) {
  const r = mulberry32(600);
  return Array.from({ length: 600 }, (_, i) => ({
    position: [c[0] + r() - 0.5, c[1] + r() - 0.5, c[2] + r() - 0.5], color: hue(i / 600), intensity: 0.01, range: 2 + r(),
  }));
}

/** Point lights in front of the transparent walls, so the walls themselves are lit. */
function lanterns() {
  return Array.from({ length: 8 }, (_, i) => ({ position: [-5 + 1.5 * i, 1 + (i % 3) * 0.7, 3.5 + 3 * (i % 2)], color: hue(i / 8), intensity: 5, range: 4.5 }));
}

// A fixed record capacity: the scenes compare the record path (and the overflow scenes the mask
// walk) against brute force on the first frame, before an automatic capacity would have grown.
const RECORDS = { maxLightsPerCluster: 126 };
const YARD_CAMERA = { eye: [0, 9, 18], target: [0, 0, -1], far: 80 };
const TRANSPARENT = [
  { mesh: () => addWall(emptyMesh(), [-3, 2, 2], 6, 4, [0, 0, 1]), alpha: 0.45, albedo: [0.9, 0.5, 0.3] },
  { mesh: () => addWall(emptyMesh(), [2, 1.5, 5], 5, 3, [0, 0, 1]), alpha: 0.6, albedo: [0.3, 0.6, 0.9], roughness: 0.3 },
];

/** @param {number} seed @param {Record<string, any>} options */
function randomRoom(seed, options) {
  const s = randomScene(seed);
  return {
    width: s.width, height: s.height, options: { ...RECORDS, maxLights: 512, tileSize: s.tileSize, slices: s.slices, ...options },
    camera: { eye: s.eye, target: s.target, fovY: s.fovY, near: s.near, far: s.far }, lights: s.lights,
    layers: [{ mesh: () => room(s.eye, 12, 8) }], exposure: 2,
  };
}

/** @type {Scene[]} */
export const SCENES = [
  {
    name: 'plaza-points-float', about: 'plaza, 256 point lights, float masks',
    build: () => ({ width: 96, height: 64, options: { ...RECORDS, maxLights: 256, tileSize: 16, slices: 16, maskFormat: 'float' },
      camera: { eye: [0, 12, 40], target: [0, 0, 0] }, lights: plazaLights(256), layers: [{ mesh: plazaMesh }] }),
  },
  {
    name: 'plaza-points-rgba8', about: 'plaza, 256 point lights, RGBA8 masks',
    build: () => ({ width: 96, height: 64, options: { ...RECORDS, maxLights: 256, tileSize: 16, slices: 16, maskFormat: 'rgba8' },
      camera: { eye: [0, 12, 40], target: [0, 0, 0] }, lights: plazaLights(256), layers: [{ mesh: plazaMesh }] }),
  },
  {
    name: 'plaza-dense-float', about: 'plaza, 2,048 short-range lights, 8 px tiles, 128x96',
    build: () => ({ width: 128, height: 96, options: { ...RECORDS, maxLights: 2048, tileSize: 8, slices: 24, maskFormat: 'float' },
      camera: { eye: [0, 6, 22], target: [0, 0, 0], far: 120 }, lights: plazaLights(2048, { range: 2.5 }), layers: [{ mesh: plazaMesh }], exposure: 1.5 }),
  },
  {
    name: 'spots-float', about: '48 spot lights of every cone width, float masks',
    build: () => ({ width: 96, height: 64, options: { ...RECORDS, maxLights: 64, tileSize: 16, slices: 16, maskFormat: 'float' },
      camera: YARD_CAMERA, lights: spots(41, 48), layers: [{ mesh: yard }], exposure: 1.2 }),
  },
  {
    name: 'spots-rgba8-no-occupancy', about: '48 tilted spots, RGBA8 masks, occupancy off',
    build: () => ({ width: 96, height: 64, options: { ...RECORDS, maxLights: 64, tileSize: 12, slices: 12, maskFormat: 'rgba8', occupancy: false },
      camera: YARD_CAMERA, lights: spots(42, 48, { down: 1.4 }), layers: [{ mesh: yard }], exposure: 1.2 }),
  },
  {
    name: 'overflow-float', about: '600 lights in one cluster, record capacity 30: the mask walk',
    build: () => ({ width: 96, height: 64, options: { maxLights: 600, tileSize: 32, slices: 8, maskFormat: 'float', maxLightsPerCluster: 30 },
      camera: { eye: [0, 3, 6], target: [0, 0.5, 0], far: 50 }, lights: crowd([0, 0.6, 0]), layers: [{ mesh: yard }], expectOverflow: true }),
  },
  {
    name: 'overflow-rgba8', about: '600 lights in one cluster, capacity 126, RGBA8 masks',
    build: () => ({ width: 64, height: 48, options: { ...RECORDS, maxLights: 600, tileSize: 16, slices: 8, maskFormat: 'rgba8' },
      camera: { eye: [0, 3, 6], target: [0, 0.5, 0], far: 50 }, lights: crowd([0, 0.6, 0]), layers: [{ mesh: yard }], expectOverflow: true }),
  },
  {
    name: 'camera-inside-float', about: 'the camera inside point and spot lights, in a room',
    build: () => ({ width: 96, height: 64, options: { ...RECORDS, maxLights: 64, tileSize: 16, slices: 16, maskFormat: 'float' },
      camera: { eye: [0, 0, 0], target: [0.3, -0.4, -5], near: 0.1, far: 40 }, layers: [{ mesh: () => room([0, 0, 0], 5, 4) }], exposure: 1.5,
      lights: [
        { position: [0.2, 0.1, -0.3], range: 6, color: [1, 0.8, 0.6], intensity: 3 },
        { position: [-0.5, 0.4, 0.4], range: 9, color: [0.4, 0.6, 1], intensity: 2 },
        { type: 'spot', position: [0, 0.2, 0.5], direction: [0, -0.3, -1], range: 12, intensity: 20, outerConeAngle: 0.5, innerConeAngle: 0.2 },
        { type: 'spot', position: [0.1, 0, 0], direction: [0.2, -1, 0], range: 4, intensity: 8, color: [0.2, 1, 0.3], outerConeAngle: 1.2 },
        ...spots(7, 20).map((l) => ({ ...l, position: [l.position[0] / 2, l.position[1] - 4, l.position[2] / 2] })),
      ] }),
  },
  {
    name: 'headlamp-rgba8', about: 'a spot light exactly at the eye, aimed along the view (a flashlight), plus a point light at the eye',
    build: () => {
      const eye = [0, 2, 9], target = [0, 0.5, 0], d = target.map((x, i) => x - eye[i]), n = Math.hypot(...d);
      return { width: 96, height: 64, options: { ...RECORDS, maxLights: 16, tileSize: 16, slices: 16, maskFormat: 'rgba8' },
        camera: { eye, target, far: 60 }, layers: [{ mesh: yard }], exposure: 3,
        lights: [
          { type: 'spot', position: eye, direction: d.map((x) => x / n), range: 25, intensity: 60, outerConeAngle: 0.45, innerConeAngle: 0.2 },
          { position: eye, range: 12, intensity: 4, color: [1, 0.85, 0.7] },
        ] };
    },
  },
  {
    name: 'near-plane-rgba8', about: 'lights behind the camera and across the near plane (near 0.5), RGBA8',
    build: () => ({ width: 80, height: 56, options: { ...RECORDS, maxLights: 64, tileSize: 8, slices: 12, maskFormat: 'rgba8' },
      camera: { eye: [0, 0, 0], target: [0, -0.3, -5], near: 0.5, far: 60 }, layers: [{ mesh: () => room([0, 0, 0], 5, 4) }], exposure: 2,
      lights: [
        ...[-1, 1].map((x) => ({ position: [x, 0, 2], range: 4, intensity: 2, color: [1, 0.5, 0.2] })), // behind, reaching forward
        { position: [0, -0.5, 3], range: 2, intensity: 5 }, // behind, does not reach the near plane
        ...Array.from({ length: 9 }, (_, i) => ({ position: [(i % 3 - 1) * 0.4, (Math.floor(i / 3) - 1) * 0.3, -0.5 + 0.1 * (i % 2)], range: 0.3 + 0.2 * (i % 4), color: hue(i / 9), intensity: 0.5 })),
        { type: 'spot', position: [0, 0, 1], direction: [0, 0, -1], range: 15, intensity: 30, outerConeAngle: 0.35, innerConeAngle: 0.1 },
        { type: 'spot', position: [0, 1, -4], direction: [0, 0, 1], range: 8, intensity: 10, color: [0.5, 0.5, 1], outerConeAngle: 0.8 },
      ] }),
  },
  {
    name: 'transparency-float', about: 'two blended walls over the yard, spots between them, float masks',
    build: () => ({ width: 96, height: 64, options: { ...RECORDS, maxLights: 64, tileSize: 16, slices: 16, maskFormat: 'float' },
      camera: YARD_CAMERA, lights: [...spots(43, 32), ...lanterns()], layers: [{ mesh: yard }, ...TRANSPARENT], exposure: 1.2 }),
  },
  {
    name: 'transparency-rgba8', about: 'blended walls lit by point lights, RGBA8 masks',
    build: () => ({ width: 96, height: 64, options: { ...RECORDS, maxLights: 256, tileSize: 16, slices: 16, maskFormat: 'rgba8' },
      camera: YARD_CAMERA, lights: plazaLights(256, { range: 5, intensity: 3 }).map((l) => ({ ...l, position: [l.position[0] / 3, l.position[1], l.position[2] / 3] })),
      layers: [{ mesh: yard }, ...TRANSPARENT], exposure: 0.7 }),
  },
  {
    name: 'depth-prepass-float', about: 'the yard and its blended walls with the module\'s depth pre-pass of the opaque layer: depth-aware culling, hidden fragments skipped, glass in front walking the masks',
    build: () => ({ width: 96, height: 64, options: { ...RECORDS, maxLights: 256, tileSize: 16, slices: 16, maskFormat: 'float' },
      camera: YARD_CAMERA, lights: [...spots(47, 48), ...lanterns()], layers: [{ mesh: yard }, ...TRANSPARENT], exposure: 1.2, depthPrepass: true }),
  },
  {
    name: 'random-seed3-float', about: 'seeded random scene (test/helpers/scenes.js seed 3) in a room, float masks',
    build: () => randomRoom(3, { maskFormat: 'float' }),
  },
  {
    name: 'random-seed13-rgba8', about: 'seeded random scene (seed 13) in a room, RGBA8 masks, occupancy off',
    build: () => randomRoom(13, { maskFormat: 'rgba8', occupancy: false }),
  },
  {
    name: 'three-forward-float', about: 'three.js r187: 16 point + 8 spot lights through the adapter, against three.js\'s own forward rendering',
    three: { width: 128, height: 72, options: { ...RECORDS, maxLights: 64, tileSize: 16, slices: 16, maskFormat: 'float' } },
  },
];
