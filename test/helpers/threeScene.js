// three.js test scenes, shared by the three.js browser tests (test/three*.browser.test.js) and
// the engine page's three.js scene (test/engines/page/three.js): a yard with every kind of
// surface the adapter must handle (MeshStandardMaterial, MeshPhysicalMaterial with clearcoat
// and sheen, an InstancedMesh, a transparent blended pane), three.js's own ambient and
// shadow-casting directional light, and seeded point and spot lights that exist both as
// three.js lights (for three.js's forward rendering) and, converted, as clustered lights.

import * as THREE from 'three';
import { hue, plazaBoxes, plazaLights } from '../../scenes/plaza.js';
import { mulberry32 } from '../../scenes/random.js';

/** @type {THREE.WebGLRenderer[]} */ const made = [];

/** Dispose of every renderer made so far and lose its context (browsers cap live WebGL contexts). */
export function freeRenderers() {
  for (const r of made.splice(0)) { r.dispose(); r.forceContextLoss(); }
}

/**
 * A WebGLRenderer on its own canvas of w x h drawing-buffer pixels (pixel ratio 1), ACES tone
 * mapping and sRGB output (three.js's default output colour space), PCF shadows.
 * @param {number} w @param {number} h @param {{antialias?: boolean}} [o]
 */
export function makeRenderer(w, h, o = {}) {
  const canvas = document.createElement('canvas');
  canvas.width = w; canvas.height = h;
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: !!o.antialias, preserveDrawingBuffer: true, alpha: false });
  renderer.setPixelRatio(1);
  renderer.setSize(w, h, false);
  renderer.toneMapping = THREE.ACESFilmicToneMapping;
  renderer.toneMappingExposure = 1.2;
  renderer.shadowMap.enabled = true;
  renderer.setClearColor(0x000000, 1);
  made.push(renderer);
  /** @type {string[]} */ const shaderErrors = [];
  renderer.debug.onShaderError = (/** @type {any} */ gl, /** @type {any} */ program, /** @type {any} */ vs, /** @type {any} */ fs) => {
    shaderErrors.push(`${gl.getProgramInfoLog(program)}\n${gl.getShaderInfoLog(fs)}`.slice(0, 2000));
  };
  return { renderer, canvas, gl: /** @type {WebGL2RenderingContext} */ (renderer.getContext()), shaderErrors };
}

/**
 * The canvas's pixels after the last render, bottom row first, RGBA8. The framebuffer is bound
 * through three.js's state, and nothing else is touched: its cache stays exactly as render()
 * left it (the state tests depend on that).
 * @param {THREE.WebGLRenderer} renderer
 */
export function readCanvas(renderer) {
  const gl = renderer.getContext();
  const px = new Uint8Array(gl.drawingBufferWidth * gl.drawingBufferHeight * 4);
  renderer.state.bindFramebuffer(gl.FRAMEBUFFER, null);
  gl.readPixels(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight, gl.RGBA, gl.UNSIGNED_BYTE, px);
  return px;
}

/**
 * One frame's clustered image and the brute-force loop's (the adapter's loop 'all'), read from
 * the canvas; the loop is left at 'all'.
 * @param {THREE.WebGLRenderer} renderer @param {import('webgl-clustered-lights/three').ClusteredLights} clustered
 * @param {THREE.Object3D} scene @param {THREE.PerspectiveCamera} camera
 */
export function clusteredAndAll(renderer, clustered, scene, camera) {
  clustered.setLoop('clustered');
  clustered.update(camera);
  renderer.render(scene, camera);
  const ours = readCanvas(renderer);
  clustered.setLoop('all');
  renderer.render(scene, camera);
  return { ours, all: readCanvas(renderer) };
}

/**
 * 16 point and 8 spot lights as three.js lights (seeded): distance 5-10 m, decay 2, spots of
 * 17-52 degrees with penumbras from 0 to 1, aimed down and out.
 * @param {number} seed
 */
export function yardLights(seed = 14) {
  const r = mulberry32(seed);
  /** @type {(THREE.PointLight | THREE.SpotLight)[]} */ const out = [];
  const color = (/** @type {number} */ h) => { const c = hue(h); return new THREE.Color().setRGB(c[0], c[1], c[2], THREE.LinearSRGBColorSpace); };
  for (let i = 0; i < 16; i++) {
    const l = new THREE.PointLight(color(r()), 3 + 6 * r(), 5 + 5 * r(), 2);
    l.position.set(-12 + 24 * r(), 0.4 + 2.6 * r(), -10 + 18 * r());
    out.push(l);
  }
  for (let i = 0; i < 8; i++) {
    const l = new THREE.SpotLight(color(r()), 20 + 30 * r(), 8 + 6 * r(), 0.3 + 0.6 * r(), r(), 2);
    l.position.set(-10 + 20 * r(), 3 + 3 * r(), -8 + 14 * r());
    l.target.position.set(l.position.x + 6 * (r() - 0.5), 0, l.position.z + 6 * (r() - 0.5));
    out.push(l);
  }
  return out;
}

/**
 * The yard: ground, boxes, a clearcoat + sheen sphere (MeshPhysicalMaterial), 12 instanced
 * cubes, a transparent pane, ambient light and a shadow-casting directional light.
 * @param {number} aspect
 */
export function yardScene(aspect) {
  const scene = new THREE.Scene();
  const std = (/** @type {number} */ c, roughness = 0.6, metalness = 0) => new THREE.MeshStandardMaterial({ color: c, roughness, metalness });
  const ground = new THREE.Mesh(new THREE.PlaneGeometry(40, 40), std(0xbbbbbb, 0.7));
  ground.rotation.x = -Math.PI / 2;
  ground.receiveShadow = true;
  scene.add(ground);
  const boxMat = std(0xddccaa, 0.5, 0.1);
  for (let i = 0; i < 5; i++) {
    const h = 1 + (i % 3);
    const box = new THREE.Mesh(new THREE.BoxGeometry(1.6, h, 1.6), boxMat);
    box.position.set(-8 + 4 * i, h / 2, -3 + (i % 2) * 4);
    box.castShadow = box.receiveShadow = true;
    scene.add(box);
  }
  const physical = new THREE.MeshPhysicalMaterial({ color: 0x88aaff, roughness: 0.35, metalness: 0.2, clearcoat: 0.7, clearcoatRoughness: 0.15, sheen: 0.4, sheenColor: 0xffccaa });
  const sphere = new THREE.Mesh(new THREE.SphereGeometry(1.4, 32, 16), physical);
  sphere.position.set(2, 1.4, 2.5);
  sphere.castShadow = true;
  scene.add(sphere);
  const cubes = new THREE.InstancedMesh(new THREE.BoxGeometry(0.6, 0.6, 0.6), std(0xffffff, 0.4, 0.3), 12);
  const m = new THREE.Matrix4(), q = new THREE.Quaternion();
  for (let i = 0; i < 12; i++) {
    q.setFromAxisAngle(new THREE.Vector3(0, 1, 0), i * 0.5);
    cubes.setMatrixAt(i, m.compose(new THREE.Vector3(-9 + 1.6 * i, 0.3 + 0.25 * (i % 3), 6), q, new THREE.Vector3(1, 1 + (i % 2), 1)));
    cubes.setColorAt(i, new THREE.Color().setHSL(i / 12, 0.6, 0.6));
  }
  scene.add(cubes);
  const glass = new THREE.MeshPhysicalMaterial({ color: 0x99ccff, roughness: 0.2, transparent: true, opacity: 0.45, depthWrite: false, side: THREE.DoubleSide });
  const pane = new THREE.Mesh(new THREE.PlaneGeometry(6, 3), glass);
  pane.position.set(-3, 1.5, 4);
  scene.add(pane);
  scene.add(new THREE.AmbientLight(0x404860, 0.6));
  const sun = new THREE.DirectionalLight(0xfff0dd, 0.5);
  sun.position.set(8, 14, 6);
  sun.castShadow = true;
  sun.shadow.mapSize.set(256, 256);
  Object.assign(sun.shadow.camera, { left: -15, right: 15, top: 15, bottom: -15, near: 1, far: 40 });
  scene.add(sun);
  const camera = new THREE.PerspectiveCamera(50, aspect, 0.1, 100);
  camera.position.set(0, 9, 18);
  camera.lookAt(0, 0, -1);
  return { scene, camera, materials: [ground.material, boxMat, physical, cubes.material, glass] };
}

/**
 * The plaza (docs/plaza.md) in three.js: 100 x 100 ground and 144 boxes, one MeshStandardMaterial,
 * and `n` plaza light records (range 4 m unless `range` says otherwise), as the benchmark uses.
 * @param {number} aspect @param {number} n @param {{range?: number, intensity?: number}} [o]
 */
export function plazaScene(aspect, n, o = {}) {
  const scene = new THREE.Scene();
  const mat = new THREE.MeshStandardMaterial({ color: new THREE.Color().setRGB(0.8, 0.8, 0.8, THREE.LinearSRGBColorSpace), roughness: 0.6, metalness: 0 });
  const ground = new THREE.Mesh(new THREE.PlaneGeometry(100, 100), mat);
  ground.rotation.x = -Math.PI / 2;
  scene.add(ground);
  for (const b of plazaBoxes()) {
    const box = new THREE.Mesh(new THREE.BoxGeometry(b.size[0], b.size[1], b.size[2]), mat);
    box.position.set(b.center[0], b.center[1], b.center[2]);
    scene.add(box);
  }
  const camera = new THREE.PerspectiveCamera(60, aspect, 0.1, 200);
  camera.position.set(0, 12, 40);
  camera.lookAt(0, 0, 0);
  return { scene, camera, material: mat, lights: plazaLights(n, { range: o.range ?? 4, intensity: o.intensity ?? 1 }) };
}
