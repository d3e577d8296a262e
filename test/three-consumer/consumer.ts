// A TypeScript application using webgl-clustered-lights/three as a consumer would: the package
// name resolves through package.json "exports" to the published dist/types (npm run build).
// Compiled by test/three.package.test.js; every @ts-expect-error must be an error, so the
// published types are checked to reject what the adapter rejects, not only to exist.
import * as THREE from 'three';
import { ClusteredLights, DEFAULT_THREE_OPTIONS, lightFromThree, rangeForIntensity } from 'webgl-clustered-lights/three';
import type { ClusteredLightsOptions, LightSpec } from 'webgl-clustered-lights/three';

const renderer = new THREE.WebGLRenderer({ antialias: true });
const options: ClusteredLightsOptions = { maxLights: 4096, tileSize: 32, slices: 24, state: 'reset', loop: 'clustered' };
const clustered = new ClusteredLights(renderer, options);
const scene = new THREE.Scene();
const material = new THREE.MeshStandardMaterial({ roughness: 0.5 });
const physical = new THREE.MeshPhysicalMaterial({ clearcoat: 1 });
const mesh = new THREE.Mesh(new THREE.BoxGeometry(), material);
scene.add(mesh);
const patched: number = clustered.patch(scene) + clustered.patch(physical) + clustered.patch([material, physical]);

const point = new THREE.PointLight(0xffaa88, 10, rangeForIntensity(10, 1 / 256), 2);
const spot = new THREE.SpotLight(0xffffff, 40, 12, Math.PI / 5, 0.3, 2);
const record: LightSpec = { type: 'spot', position: [0, 4, 0], direction: [0, -1, 0], range: 8, outerConeAngle: 0.6 };
clustered.setLights([point, spot, record, lightFromThree(point)]);
clustered.setLight(3, { position: [1, 1, 1], color: [1, 0.5, 0.2], intensity: 2, range: 3 });

const camera = new THREE.PerspectiveCamera(60, 16 / 9, 0.1, 200);
renderer.setAnimationLoop(() => {
  clustered.update(camera);
  renderer.render(scene, camera);
});

const count: number = clustered.lightCount;
const tile: number | 'auto' = DEFAULT_THREE_OPTIONS.tileSize;
const loop: 'clustered' | 'all' = clustered.loop;
const materials: THREE.Material[] = clustered.materials;
const target = new THREE.WebGLRenderTarget(4, 4, { type: THREE.FloatType });
clustered.useGpuLights({ texture: target.texture, count: 16 });
clustered.useGpuLights(null);
clustered.readClusters().then((r) => r.stats.overflowed);
export const used = [patched, count, tile, loop, materials, clustered.info.three.revision, clustered.core.maskFormat];

// @ts-expect-error unknown option
new ClusteredLights(renderer, { maxLightz: 4 });
// @ts-expect-error state is 'reset' or 'restore'
new ClusteredLights(renderer, { state: 'fast' });
// @ts-expect-error the clusters need a PerspectiveCamera
clustered.update(new THREE.OrthographicCamera());
// @ts-expect-error a light record needs a range
clustered.setLights([{ position: [0, 0, 0] }]);
// @ts-expect-error patch takes materials or objects
clustered.patch('MeshStandardMaterial');
// @ts-expect-error the loop is 'clustered' or 'all'
clustered.setLoop('brute');
