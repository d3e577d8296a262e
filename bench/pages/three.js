// Bench page: three.js r187 WebGLRenderer with forward point lights (no clustering on WebGL2),
// configured per docs/plaza.md: PointLight(color, intensity, range, decay 2) falls off as the
// same windowed inverse square as ours; MeshStandardMaterial; linear output, no tone mapping.
// Every light is evaluated for every pixel; above a few hundred lights the program fails to link
// (uniform limits), which the page reports instead of a time.

import * as THREE from 'three';
import { createEngine } from './engineCase.js';
import { plazaBoxes } from './scene.js';

/**
 * The plaza in three.js (docs/plaza.md): renderer, ground and boxes, camera; no lights. The
 * "three.js + ours" page (threeOurs.js) builds the same.
 * @param {HTMLCanvasElement} canvas @param {any} def
 */
export function plazaThree(canvas, def) {
  if (def.name !== 'plaza') throw new Error('the three.js pages render the plaza only');
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: false, alpha: false, stencil: false, preserveDrawingBuffer: false });
  renderer.setPixelRatio(1);
  renderer.setSize(canvas.width, canvas.height, false);
  renderer.outputColorSpace = THREE.LinearSRGBColorSpace;
  renderer.toneMapping = THREE.NoToneMapping;
  renderer.setClearColor(0x000000, 1);
  /** @type {string[]} */ const shaderErrors = [];
  renderer.debug.onShaderError = (/** @type {WebGLRenderingContext} */ gl, /** @type {WebGLProgram} */ program) => { shaderErrors.push(String(gl.getProgramInfoLog(program)).slice(0, 300)); };
  const scene = new THREE.Scene();
  const c = def.camera;
  const camera = new THREE.PerspectiveCamera((c.fovY * 180) / Math.PI, canvas.width / canvas.height, c.near, c.far);
  camera.position.set(c.eye[0], c.eye[1], c.eye[2]);
  camera.up.set(c.up[0], c.up[1], c.up[2]);
  camera.lookAt(c.target[0], c.target[1], c.target[2]);
  const albedo = def.material.albedo;
  const mat = new THREE.MeshStandardMaterial({ color: new THREE.Color().setRGB(albedo[0], albedo[1], albedo[2], THREE.LinearSRGBColorSpace), roughness: def.material.roughness, metalness: def.material.metallic });
  const ground = new THREE.Mesh(new THREE.PlaneGeometry(100, 100), mat);
  ground.rotation.x = -Math.PI / 2; // normal +Y
  scene.add(ground);
  for (const b of plazaBoxes()) {
    const m = new THREE.Mesh(new THREE.BoxGeometry(b.size[0], b.size[1], b.size[2]), mat);
    m.position.set(b.center[0], b.center[1], b.center[2]);
    scene.add(m);
  }
  const moveCamera = (/** @type {number} */ dy) => { camera.position.y = c.eye[1] + dy; camera.lookAt(c.target[0], c.target[1], c.target[2]); };
  return { renderer, scene, camera, shaderErrors, moveCamera, gl: /** @type {WebGL2RenderingContext} */ (renderer.getContext()) };
}

/** @param {HTMLCanvasElement} canvas @param {any} def */
async function setup(canvas, def) {
  const { renderer, scene, camera, shaderErrors, moveCamera, gl } = plazaThree(canvas, def);
  for (const l of def.lights) {
    const p = new THREE.PointLight(new THREE.Color().setRGB(l.color[0], l.color[1], l.color[2], THREE.LinearSRGBColorSpace), l.intensity, l.range, 2);
    p.position.set(l.position[0], l.position[1], l.position[2]);
    scene.add(p);
  }
  return {
    gl,
    ready() {
      renderer.compile(scene, camera);
      renderer.render(scene, camera);
      if (shaderErrors.length) throw new Error(`program failed to link with ${def.lights.length} lights: ${shaderErrors[0]}`);
    },
    render: () => renderer.render(scene, camera),
    moveCamera,
    lightsUsed: () => (shaderErrors.length ? 0 : def.lights.length),
    config: { renderer: 'WebGLRenderer', lights: 'PointLight (forward, all per pixel)', decay: 2 },
    dispose: () => { renderer.dispose(); renderer.forceContextLoss(); },
  };
}

/** The three method of a group. @param {any} cfg */
export const createThree = (cfg) => createEngine(cfg, setup, true);
