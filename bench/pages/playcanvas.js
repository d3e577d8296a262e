// Bench page: PlayCanvas 2 clustered lighting, configured per docs/plaza.md: a 48 x 1 x 48 world
// grid for this flat scene, up to 255 lights per cell, maxLights raised from its default 255
// (PlayCanvas clamps it to MAX_TEXTURE_SIZE - 1 and ignores extra lights silently), shadows and
// cookies off, omni lights with LIGHTFALLOFF_LINEAR (method 'playcanvas') or
// LIGHTFALLOFF_INVERSESQUARED (method 'playcanvas-isq', its physically based mode), no tone
// mapping, no gamma. Its falloff and unnormalised diffuse differ from ours, so its image is not compared.

import * as pc from 'playcanvas';
import { createEngine } from './engineCase.js';
import { plazaBoxes } from './scene.js';

const gamma = (/** @type {number} */ v) => v ** (1 / 2.2); // PlayCanvas linearises colours with pow 2.2

/** @param {HTMLCanvasElement} canvas @param {any} def @param {any} cfg */
async function setup(canvas, def, cfg) {
  const falloff = cfg.method === 'playcanvas-isq' ? pc.LIGHTFALLOFF_INVERSESQUARED : pc.LIGHTFALLOFF_LINEAR;
  if (def.name !== 'plaza') throw new Error('the PlayCanvas page renders the plaza only');
  const app = new pc.Application(canvas, { graphicsDeviceOptions: { antialias: false, alpha: false, stencil: false, preserveDrawingBuffer: false, deviceTypes: ['webgl2'] } });
  app.setCanvasFillMode(pc.FILLMODE_NONE, canvas.width, canvas.height);
  app.setCanvasResolution(pc.RESOLUTION_FIXED, canvas.width, canvas.height);
  const gl = /** @type {WebGL2RenderingContext} */ (/** @type {any} */ (app.graphicsDevice).gl);
  app.scene.ambientLight = new pc.Color(0, 0, 0);
  app.scene.clusteredLightingEnabled = true;
  const lighting = app.scene.lighting;
  lighting.cells = new pc.Vec3(48, 1, 48);
  lighting.maxLightsPerCell = 255;
  lighting.maxLights = def.lights.length;
  lighting.shadowsEnabled = false;
  lighting.cookiesEnabled = false;
  lighting.areaLightsEnabled = false;
  const c = def.camera;
  const camera = new pc.Entity('camera');
  camera.addComponent('camera', {
    clearColor: new pc.Color(0, 0, 0, 1), fov: (c.fovY * 180) / Math.PI, nearClip: c.near, farClip: c.far,
    toneMapping: pc.TONEMAP_NONE, gammaCorrection: pc.GAMMA_NONE,
  });
  camera.setPosition(c.eye[0], c.eye[1], c.eye[2]);
  camera.lookAt(new pc.Vec3(c.target[0], c.target[1], c.target[2]), new pc.Vec3(c.up[0], c.up[1], c.up[2]));
  app.root.addChild(camera);
  const mat = new pc.StandardMaterial();
  mat.useMetalness = true; mat.metalness = def.material.metallic; mat.gloss = 1 - def.material.roughness;
  mat.diffuse = new pc.Color(gamma(def.material.albedo[0]), gamma(def.material.albedo[1]), gamma(def.material.albedo[2]));
  mat.update();
  const add = (/** @type {'plane' | 'box'} */ type, /** @type {number[]} */ pos, /** @type {number[]} */ scale) => {
    const e = new pc.Entity();
    e.addComponent('render', { type, material: mat, castShadows: false, receiveShadows: false });
    e.setPosition(pos[0], pos[1], pos[2]); e.setLocalScale(scale[0], scale[1], scale[2]);
    app.root.addChild(e);
  };
  add('plane', [0, 0, 0], [100, 1, 100]);
  for (const b of plazaBoxes()) add('box', b.center, b.size);
  for (const l of def.lights) {
    const e = new pc.Entity();
    e.addComponent('light', {
      type: 'omni', color: new pc.Color(gamma(l.color[0]), gamma(l.color[1]), gamma(l.color[2])), intensity: l.intensity,
      range: l.range, falloffMode: falloff, castShadows: false,
    });
    e.setPosition(l.position[0], l.position[1], l.position[2]);
    app.root.addChild(e);
  }
  app.start();
  if (app.frameRequestId != null) cancelAnimationFrame(app.frameRequestId); // frames are driven by the bench loop
  const render = () => { app.update(0); app.render(); };
  return {
    gl, ready: () => {}, render,
    moveCamera: (/** @type {number} */ dy) => {
      camera.setPosition(c.eye[0], c.eye[1] + dy, c.eye[2]);
      camera.lookAt(new pc.Vec3(c.target[0], c.target[1], c.target[2]), new pc.Vec3(c.up[0], c.up[1], c.up[2]));
    },
    // The lights in this frame's world cluster (slot 0 is PlayCanvas's reserved "no light").
    lightsUsed: () => {
      const a = /** @type {any} */ (app.renderer).worldClustersAllocator?._allocated?.[0];
      return a ? a._usedLights.length - 1 : 0;
    },
    config: { clusteredLightingEnabled: true, cells: [48, 1, 48], maxLightsPerCell: 255, maxLights: lighting.maxLights, falloff: falloff === pc.LIGHTFALLOFF_LINEAR ? 'LIGHTFALLOFF_LINEAR' : 'LIGHTFALLOFF_INVERSESQUARED' },
    dispose: () => app.destroy(),
  };
}

/** The playcanvas method of a group. @param {any} cfg */
export const createPlaycanvas = (cfg) => createEngine(cfg, setup, false);
