// Bench page: Babylon.js 9 ClusteredLightContainer (WebGL2), configured per docs/plaza.md:
// PBR material with glTF light falloff (the same windowed inverse square as ours), linear output,
// lights created outside the scene and added to the container, vertical tiles shrunk so the
// tile mask (horizontalTiles x verticalTiles x ceil(N / 23) texels) fits MAX_TEXTURE_SIZE.

import { Engine } from '@babylonjs/core/Engines/engine.js';
import { Scene } from '@babylonjs/core/scene.js';
import { FreeCamera } from '@babylonjs/core/Cameras/freeCamera.js';
import { Color3, Color4 } from '@babylonjs/core/Maths/math.color.js';
import { Vector3 } from '@babylonjs/core/Maths/math.vector.js';
import { CreateBox } from '@babylonjs/core/Meshes/Builders/boxBuilder.js';
import { CreateGround } from '@babylonjs/core/Meshes/Builders/groundBuilder.js';
import { PBRMaterial } from '@babylonjs/core/Materials/PBR/pbrMaterial.js';
import { PointLight } from '@babylonjs/core/Lights/pointLight.js';
import { ClusteredLightContainer } from '@babylonjs/core/Lights/Clustered/index.js';
import { createEngine } from './engineCase.js';
import { plazaBoxes } from './scene.js';

/** @param {HTMLCanvasElement} canvas @param {any} def */
async function setup(canvas, def) {
  if (def.name !== 'plaza') throw new Error('the Babylon.js page renders the plaza only');
  const engine = new Engine(canvas, false, { antialias: false, stencil: false, preserveDrawingBuffer: false, alpha: false }, false);
  const gl = /** @type {WebGL2RenderingContext} */ (/** @type {any} */ (engine)._gl);
  const maxTex = gl.getParameter(gl.MAX_TEXTURE_SIZE);
  const batch = /** @type {any} */ (engine)._caps.shaderFloatPrecision; // lights per mask batch (23 on desktop)
  const batches = Math.ceil(def.lights.length / batch);
  // Its light data texture is 5 x (batches * 23) texels: beyond MAX_TEXTURE_SIZE texImage2D fails.
  if (batches * batch > maxTex) { engine.dispose(); throw new Error(`not supported: ${def.lights.length} lights need a 5 x ${batches * batch} light data texture, MAX_TEXTURE_SIZE is ${maxTex}`); }
  const scene = new Scene(engine);
  scene.useRightHandedSystem = true; // +X to the right, as in the other engines (docs/plaza.md)
  scene.clearColor = new Color4(0, 0, 0, 1);
  scene.ambientColor = new Color3(0, 0, 0);
  scene.imageProcessingConfiguration.applyByPostProcess = true; // no post-process: linear, no tone mapping
  scene.skipFrustumClipping = false;
  const c = def.camera;
  const cam = new FreeCamera('camera', new Vector3(...c.eye), scene);
  cam.setTarget(new Vector3(...c.target));
  cam.fov = c.fovY; cam.minZ = c.near; cam.maxZ = c.far;
  const mat = new PBRMaterial('plaza', scene);
  mat.albedoColor = new Color3(...def.material.albedo);
  mat.metallic = def.material.metallic; mat.roughness = def.material.roughness;
  mat.environmentIntensity = 0;
  mat.useGLTFLightFalloff = true;
  const ground = CreateGround('ground', { width: 100, height: 100 }, scene);
  ground.material = mat;
  for (const [i, b] of plazaBoxes().entries()) {
    const m = CreateBox(`box${i}`, { width: b.size[0], height: b.size[1], depth: b.size[2] }, scene);
    m.position.set(b.center[0], b.center[1], b.center[2]);
    m.material = mat;
  }
  const container = new ClusteredLightContainer('clustered', [], scene);
  const verticalTiles = Math.min(64, Math.floor(maxTex / batches));
  container.verticalTiles = verticalTiles;
  for (const [i, l] of def.lights.entries()) {
    // dontAddToScene: thousands of scene lights first cost tens of seconds of setup (docs/plaza.md)
    const p = new PointLight(`l${i}`, new Vector3(...l.position), scene, true);
    p.diffuse = new Color3(...l.color); p.specular = new Color3(...l.color);
    p.intensity = l.intensity; p.range = l.range;
    container.addLight(p);
  }
  return {
    gl, ready: () => scene.whenReadyAsync(), render: () => scene.render(), lightsUsed: () => container.lights.length,
    moveCamera: (/** @type {number} */ dy) => { cam.position.y = c.eye[1] + dy; },
    config: { container: 'ClusteredLightContainer', horizontalTiles: container.horizontalTiles, verticalTiles, depthSlices: container.depthSlices, batchSize: batch, supported: container.isSupported },
    dispose: () => engine.dispose(),
  };
}

/** The babylon method of a group. @param {any} cfg */
export const createBabylon = (cfg) => createEngine(cfg, setup, true);
