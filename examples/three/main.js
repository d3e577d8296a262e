// A three.js city at night lit by thousands of moving clustered lights (README "three.js"):
// three.js's WebGLRenderer, MeshStandardMaterial / MeshPhysicalMaterial, InstancedMesh, a
// shadow-casting moon, fog, ACES tone mapping and OrbitControls, with webgl-clustered-lights/three
// culling and listing the lights on the GPU. The lights live on the GPU too: a fragment pass
// writes their positions into a float render target in the store layout every frame (README
// "Lights that live on the GPU"), so the CPU does no per-light work at any count.
//   npm run example:three            then http://127.0.0.1:5174/ (?lights=16384 for more)
// The page builds its own canvas and stats panel, so any HTML shell can host it (index.html
// here, playground/three.html in the playground).

import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { LIGHT_TEXELS, LIGHTS_PER_ROW, POINT_MARK } from 'webgl-clustered-lights';
import { ClusteredLights } from 'webgl-clustered-lights/three';

const params = new URLSearchParams(location.search);
const N = Math.max(1, Math.min(65536, Number(params.get('lights')) || 4096));
const BLOCKS = 14, PITCH = 9; // 14 x 14 blocks, streets 9 m apart

const canvas = document.createElement('canvas');
canvas.style.cssText = 'display:block;width:100vw;height:100vh';
const stats = document.createElement('div');
stats.style.cssText = 'position:fixed;left:8px;top:8px;padding:6px 9px;background:rgba(0,0,0,.6);color:#ddd;font:12px/1.45 system-ui,sans-serif;border-radius:4px;white-space:pre;pointer-events:none';
document.body.style.margin = '0';
document.body.append(canvas, stats);

const renderer = new THREE.WebGLRenderer({ canvas, antialias: true });
renderer.setPixelRatio(Math.min(2, devicePixelRatio));
renderer.setSize(innerWidth, innerHeight, false);
renderer.toneMapping = THREE.ACESFilmicToneMapping;
renderer.shadowMap.enabled = true;

const scene = new THREE.Scene();
scene.background = new THREE.Color(0x05070d);
scene.fog = new THREE.Fog(0x05070d, 60, 170);
const camera = new THREE.PerspectiveCamera(55, innerWidth / innerHeight, 0.3, 400);
camera.position.set(34, 30, 62);
const controls = new OrbitControls(camera, canvas);
controls.target.set(0, 0, 0);
controls.enableDamping = true;
controls.maxPolarAngle = Math.PI * 0.48;

// The city: ground, one InstancedMesh of towers, a glass dome in the middle.
const half = (BLOCKS * PITCH) / 2;
const ground = new THREE.Mesh(new THREE.PlaneGeometry(2 * half + 40, 2 * half + 40), new THREE.MeshStandardMaterial({ color: 0x3a3d44, roughness: 0.85 }));
ground.rotation.x = -Math.PI / 2;
ground.receiveShadow = true;
scene.add(ground);
const towers = new THREE.InstancedMesh(new THREE.BoxGeometry(1, 1, 1), new THREE.MeshStandardMaterial({ roughness: 0.55, metalness: 0.15 }), BLOCKS * BLOCKS);
const m = new THREE.Matrix4(), color = new THREE.Color();
let k = 0;
for (let i = 0; i < BLOCKS; i++) for (let j = 0; j < BLOCKS; j++) {
  const h = 2 + ((i * 7 + j * 13) % 9) * 1.6 + (Math.abs(i - BLOCKS / 2) + Math.abs(j - BLOCKS / 2) < 4 ? 8 : 0);
  const x = -half + PITCH * (i + 0.5), z = -half + PITCH * (j + 0.5);
  towers.setMatrixAt(k, m.makeScale(5.6, h, 5.6).setPosition(x, h / 2, z));
  towers.setColorAt(k++, color.setHSL(0.58 + 0.08 * Math.sin(i * 3.1 + j), 0.12, 0.55 + 0.2 * ((i + j) % 2)));
}
towers.castShadow = towers.receiveShadow = true;
scene.add(towers);
const dome = new THREE.Mesh(new THREE.SphereGeometry(3.2, 48, 24, 0, Math.PI * 2, 0, Math.PI / 2),
  new THREE.MeshPhysicalMaterial({ color: 0xaaccff, roughness: 0.1, metalness: 0, clearcoat: 1, transparent: true, opacity: 0.55 }));
dome.position.set(PITCH / 2, 0, PITCH / 2);
scene.add(dome);
scene.add(new THREE.HemisphereLight(0x324060, 0x101010, 0.35));
const moon = new THREE.DirectionalLight(0x9fb4ff, 0.35);
moon.position.set(-40, 70, 30);
moon.castShadow = true;
moon.shadow.mapSize.set(1024, 1024);
Object.assign(moon.shadow.camera, { left: -half, right: half, top: half, bottom: -half, near: 10, far: 200 });
scene.add(moon);

// The lights, on the GPU: one fragment per store texel; light i drives along a street (x or z),
// at its own speed and height, in its own colour. The layout constants come from the package.
const rows = Math.ceil(N / LIGHTS_PER_ROW);
const lightsTarget = new THREE.WebGLRenderTarget(LIGHTS_PER_ROW * LIGHT_TEXELS, rows, { type: THREE.FloatType, minFilter: THREE.NearestFilter, magFilter: THREE.NearestFilter, depthBuffer: false });
const motion = new THREE.ShaderMaterial({
  glslVersion: THREE.GLSL3,
  uniforms: { time: { value: 0 } },
  vertexShader: 'void main() { gl_Position = vec4(position.xy, 0.0, 1.0); }',
  fragmentShader: /* glsl */ `
    precision highp float;
    uniform float time;
    out vec4 texel;
    float hash(float x) { return fract(sin(x * 12.9898) * 43758.5453); }
    vec3 hue(float h) { return clamp(abs(mod(h * 6.0 + vec3(0.0, 4.0, 2.0), 6.0) - 3.0) - 1.0, 0.0, 1.0); }
    void main() {
      int col = int(gl_FragCoord.x), row = int(gl_FragCoord.y);
      int i = row * ${LIGHTS_PER_ROW} + col / ${LIGHT_TEXELS}, t = col - (col / ${LIGHT_TEXELS}) * ${LIGHT_TEXELS};
      float f = float(i);
      float street = (floor(hash(f) * ${BLOCKS + 1}.0) - ${BLOCKS / 2}.0) * ${PITCH}.0;
      float along = mod(hash(f + 0.3) * ${2 * half}.0 + time * (2.0 + 6.0 * hash(f + 0.7)) * (hash(f + 0.9) < 0.5 ? -1.0 : 1.0), ${2 * half}.0) - ${half}.0;
      float lane = (hash(f + 1.3) - 0.5) * 3.0;
      vec3 p = hash(f + 1.7) < 0.5 ? vec3(street + lane, 0.6 + 2.0 * hash(f + 2.1), along) : vec3(along, 0.6 + 2.0 * hash(f + 2.1), street + lane);
      if (t == 0) texel = vec4(p, 5.0);                                 // position, range (three.js distance) 5 m
      else if (t == 1) texel = vec4(hue(hash(f + 2.9)) * 6.0, ${POINT_MARK.toFixed(1)}); // colour * intensity (candela), point light
      else texel = vec4(0.0, -1.0, 0.0, ${POINT_MARK.toFixed(1)});
    }`,
});
const quad = new THREE.Mesh(new THREE.PlaneGeometry(2, 2), motion);
const quadCamera = new THREE.OrthographicCamera();

const clustered = new ClusteredLights(renderer, { maxLights: N, tileSize: 32, slices: 24 });
clustered.patch(scene);
clustered.useGpuLights({ texture: lightsTarget.texture, count: N });

addEventListener('resize', () => {
  renderer.setSize(innerWidth, innerHeight, false); // update() follows the new size
  camera.aspect = innerWidth / innerHeight;
  camera.updateProjectionMatrix();
});

let frames = 0, cpu = 0, last = performance.now();
renderer.setAnimationLoop((/** @type {number} */ now) => {
  const t0 = performance.now();
  controls.update();
  motion.uniforms.time.value = now / 1000;
  renderer.setRenderTarget(lightsTarget); // move the lights (GPU)
  renderer.render(quad, quadCamera);
  renderer.setRenderTarget(null);
  clustered.update(camera); // cull and list them (GPU)
  renderer.render(scene, camera); // three.js shades them through its own BRDF
  cpu += performance.now() - t0;
  frames++;
  if (now - last > 500) {
    const g = clustered.info.grid, calls = renderer.info.render.calls;
    stats.textContent = `${N.toLocaleString()} moving lights (on the GPU), three.js r${THREE.REVISION}\n` +
      `${((frames * 1000) / (now - last)).toFixed(1)} fps, CPU ${(cpu / frames).toFixed(2)} ms / frame (update + render)\n` +
      `${g ? `${g.tilesX} x ${g.tilesY} tiles x ${g.slices} slices` : ''}, ${clustered.maskFormat} masks, ${calls} draw calls, ${renderer.info.programs?.length} programs\n` +
      'drag to orbit, wheel to zoom; ?lights=N';
    frames = 0; cpu = 0; last = now;
  }
});
