// ClusteredLights: the module on a three.js WebGLRenderer's own context. It owns one clustered
// lighting (createClusteredLighting), patches three.js's lit materials to walk its lists
// (materials.js, shader.js), hands the lists' textures to three.js as ExternalTextures (three.js
// binds them on texture units it allocates itself, after the material's own, so nothing
// collides) and, after update() has run the GPU passes, leaves three.js's cache of GL state true.
//
// The state hand-back. update() restores every binding it touches but, by default, leaves blend
// function, blend equation and colour mask at GL defaults (reading them is a synchronous round
// trip in Chromium). three.js caches all of them, so the adapter either calls
// renderer.resetState() after the passes ('reset', the default: cheaper, see README "three.js",
// and right whatever the passes touch) or makes update() restore everything exactly ('restore':
// preserveState 'all'). 'reset' puts back what resetState() forgets: the render target (with
// its viewport and scissor), the cube face and mip level, and reversed depth. A frame in which
// update() made no GL call (nothing changed) needs neither.

import { ExternalTexture, REVISION, ShaderChunk, Vector4 } from 'three';
import { FRAME_UNIFORMS } from '../../glsl/frameUniforms.js';
import * as check from '../check.js';
import { DEFAULT_OPTIONS, StateError, createClusteredLighting } from '../index.js';
import { createPatcher } from './materials.js';
import { THREE_UNIFORMS } from './shader.js';
import { toLightSpecs } from './threeLights.js';

/** The module's object (README "API"). @typedef {ReturnType<typeof createClusteredLighting>} ClusteredLighting */
/** A light record (README "API"). @typedef {import('../lights.js').LightSpec} LightSpec */
/** What setLights() takes: a light record or a three.js PointLight / SpotLight. @typedef {LightSpec | import('three').PointLight | import('three').SpotLight} AnyLight */

/** The three.js release whose templates the adapter patches (package.json peerDependencies). */
export const THREE_REVISION = '187';

const CORE_KEYS = /** @type {const} */ (['maxLights', 'tileSize', 'slices', 'sliceNear', 'maxLightsPerCluster', 'maskFormat', 'occupancy', 'lodPixels', 'checkErrors', 'gpuTimers', 'culling', 'lightOrder']);

/**
 * Options of new ClusteredLights(renderer, options): the module's options that apply (README
 * "API"), plus the adapter's own. Unknown keys are rejected.
 * @typedef {Pick<import('../options.js').ClusteredLightingOptions, typeof CORE_KEYS[number]> & {
 *   state?: 'reset' | 'restore', loop?: 'clustered' | 'all'}} ClusteredLightsOptions
 *   state: how three.js's GL state cache is kept true after update() ('reset': renderer.resetState(); 'restore': exact
 *   restore, preserveState 'all'); loop: 'clustered' walks each fragment's cluster list, 'all' every light (the brute-force
 *   reference, for tests)
 */

/** Defaults of the options, in plain sight. */
export const DEFAULT_THREE_OPTIONS = Object.freeze({
  maxLights: DEFAULT_OPTIONS.maxLights, tileSize: DEFAULT_OPTIONS.tileSize, slices: DEFAULT_OPTIONS.slices, sliceNear: DEFAULT_OPTIONS.sliceNear,
  maxLightsPerCluster: DEFAULT_OPTIONS.maxLightsPerCluster, maskFormat: DEFAULT_OPTIONS.maskFormat, occupancy: DEFAULT_OPTIONS.occupancy,
  lodPixels: DEFAULT_OPTIONS.lodPixels, checkErrors: DEFAULT_OPTIONS.checkErrors, gpuTimers: DEFAULT_OPTIONS.gpuTimers, culling: DEFAULT_OPTIONS.culling,
  lightOrder: DEFAULT_OPTIONS.lightOrder, state: /** @type {'reset' | 'restore'} */ ('reset'), loop: /** @type {'clustered' | 'all'} */ ('clustered'),
});

/** Options of the module the adapter decides itself, and why. */
const DECIDED = {
  depthCulling: 'needs the depth of the shaded viewport as a texture, which WebGLRenderer does not expose for the canvas',
  preserveState: 'the adapter sets it from its own `state` option',
};

/** Clustered point and spot lights for three.js's MeshStandardMaterial, MeshPhysicalMaterial (and Phong, Lambert, Toon). */
export class ClusteredLights {
  /** @type {import('three').WebGLRenderer} */ #renderer;
  /** @type {WebGL2RenderingContext} */ #gl;
  /** @type {ClusteredLighting} */ #cl = /** @type {any} */ (null);
  /** @type {Record<string, {value: any}>} */ #uniforms = {};
  /** @type {Set<string>} */ #textureNames;
  /** @type {ReturnType<typeof createPatcher>} */ #patcher;
  #state; #loop; #chunk = ''; #disposed = false;
  /** @type {{texture?: any, buffer?: WebGLBuffer, count: number} | null} */ #gpu = null;
  /** @type {WebGLTexture | null} */ #gpuHanded = null;
  #viewport = new Vector4();
  #onRestored = () => { this.#gpuHanded = null; this.#refreshChunk(); };

  /**
   * @param {import('three').WebGLRenderer} renderer a WebGLRenderer (WebGL2); its context is shared
   * @param {ClusteredLightsOptions} [options]
   */
  constructor(renderer, options) {
    const r = /** @type {any} */ (renderer);
    if (!r || r.isWebGLRenderer !== true) {
      throw new TypeError(`renderer=${check.show(renderer)}, must be a three.js WebGLRenderer${r && r.isWebGPURenderer ? ' (WebGPURenderer has no WebGL2 context to share)' : ''}`);
    }
    for (const [k, why] of Object.entries(DECIDED)) {
      if (options && typeof options === 'object' && k in options) throw new TypeError(`ClusteredLights: option "${k}" is not available: it ${why}`);
    }
    const o = check.options('ClusteredLights', options, DEFAULT_THREE_OPTIONS);
    this.#state = check.oneOf('state', o.state, /** @type {const} */ (['reset', 'restore']));
    this.#loop = check.oneOf('loop', o.loop, /** @type {const} */ (['clustered', 'all']));
    if (REVISION !== THREE_REVISION) console.warn(`webgl-clustered-lights/three: made for three.js r${THREE_REVISION}, running with r${REVISION}`);
    this.#renderer = renderer;
    this.#gl = /** @type {WebGL2RenderingContext} */ (renderer.getContext());
    const core = Object.fromEntries(CORE_KEYS.map((k) => [k, o[k]]));
    /** @type {ClusteredLighting | undefined} */ let cl;
    const vp = renderer.getCurrentViewport(this.#viewport);
    this.#handBack(() => {
      cl = createClusteredLighting(this.#gl, { ...core, preserveState: this.#state === 'restore' ? 'all' : 'bindings' });
      cl.resize(Math.max(1, vp.z), Math.max(1, vp.w)); // the grid's textures exist from here on (uniforms)
    });
    this.#cl = /** @type {ClusteredLighting} */ (cl);
    this.#textureNames = new Set(this.#cl.textureUniforms);
    this.#uniforms[THREE_UNIFORMS.lightsToView] = { value: new Float32Array(16) };
    this.#uniforms[THREE_UNIFORMS.viewToLights] = { value: new Float32Array(16) };
    this.#uniforms[THREE_UNIFORMS.count] = { value: 0 };
    this.#refreshChunk();
    this.#patcher = createPatcher({
      chunk: () => this.#chunk, all: () => this.#loop === 'all', uniforms: () => this.#uniforms,
      lightsFragmentBegin: () => ShaderChunk.lights_fragment_begin,
    });
    // After the module's own listener (registered first, in createClusteredLighting) rebuilt it.
    this.#gl.canvas.addEventListener('webglcontextrestored', this.#onRestored);
  }

  /** The chunk of the current configuration (it may change with the mask format after a context restore). */
  #refreshChunk() {
    const chunk = this.#cl.glsl;
    // Names only: the values exist from the first update() on (the frame fills them in).
    for (const name of [...Object.keys(FRAME_UNIFORMS), ...this.#textureNames]) {
      this.#uniforms[name] ||= { value: this.#textureNames.has(name) ? new ExternalTexture(null) : null };
    }
    if (chunk !== this.#chunk && this.#chunk) this.#patcher.recompile();
    this.#chunk = chunk;
  }

  #alive() {
    if (this.#disposed) throw new StateError('this ClusteredLights was disposed; create a new one');
  }

  /**
   * Run `f`, which makes GL calls of the module's, and leave three.js's state cache true.
   * @param {() => void} f @param {() => boolean} [touched] whether f made any GL call
   */
  #handBack(f, touched = () => true) {
    const r = this.#renderer;
    if (this.#state === 'restore' || this.#gl.isContextLost()) { f(); return; }
    const target = r.getRenderTarget(), face = r.getActiveCubeFace(), mip = r.getActiveMipmapLevel();
    const reversed = r.state.buffers.depth.getReversed();
    try { f(); } finally {
      if (touched()) this.#resetThree(target, face, mip, reversed);
    }
  }

  /**
   * renderer.resetState(), and what it forgets put back.
   * @param {import('three').WebGLRenderTarget | null} target @param {number} face @param {number} mip @param {boolean} reversed
   */
  #resetThree(target, face, mip, reversed) {
    const r = this.#renderer;
    r.resetState();
    if (reversed) r.state.buffers.depth.setReversed(true);
    r.setRenderTarget(target, face, mip);
  }

  /**
   * Patch materials to shade the clustered lights (onBeforeCompile, with a customProgramCacheKey):
   * a material, an array of them, or an Object3D whose meshes' lit materials are all patched.
   * Every material is checked before any is patched. Returns how many materials `target` holds.
   * @param {import('three').Material | import('three').Material[] | import('three').Object3D} target
   * @returns {number}
   */
  patch(target) { this.#alive(); return this.#patcher.patch(target); }

  /**
   * Give materials back their own shaders (and the hooks they had before patch()).
   * @param {import('three').Material | import('three').Material[] | import('three').Object3D} target
   */
  unpatch(target) { this.#alive(); this.#patcher.unpatch(target); }

  /** The patched materials. @returns {import('three').Material[]} */
  get materials() { return this.#patcher.materials; }

  /**
   * Set lights start.. and, when start is 0, make their number the light count. Each is a light
   * record (README "API") or a three.js PointLight / SpotLight, converted once (its world
   * position, direction, colour, intensity, distance, angle and penumbra at this call). All are
   * checked before any is written.
   * @param {ReadonlyArray<AnyLight>} lights
   * @param {number} [start]
   */
  setLights(lights, start = 0) { this.#alive(); this.#cl.setLights(toLightSpecs(lights, start), start); }

  /**
   * Set light i (a record or a three.js PointLight / SpotLight, converted now). Only changed
   * lights are uploaded at the next update().
   * @param {number} i @param {AnyLight} light
   */
  setLight(i, light) { this.#alive(); this.#cl.setLight(i, toLightSpecs([light], i)[0]); }

  /** @param {number} i @returns {LightSpec | null} */
  getLight(i) { return this.#cl.getLight(i); }

  /** Lights shaded: 0 .. lightCount - 1. */
  get lightCount() { return this.#cl.lightCount; }
  set lightCount(n) { this.setLightCount(n); }
  /** @param {number} n */
  setLightCount(n) { this.#alive(); this.#cl.setLightCount(n); }

  /**
   * Lights that live on the GPU (README "Lights that live on the GPU"): an RGBA32F texture in the
   * store layout (a WebGLTexture, or a three.js Texture such as a render target's, looked up at
   * every update() so a re-created one is followed) or a WebGLBuffer, and the light count. null:
   * back to the lights set with setLights.
   * @param {{texture?: WebGLTexture | import('three').Texture, buffer?: WebGLBuffer, count: number} | null} src
   */
  useGpuLights(src) {
    this.#alive();
    if (src !== null && (typeof src !== 'object' || !(src.texture || src.buffer))) {
      throw new TypeError(`useGpuLights(${check.show(src)}): pass {texture, count}, {buffer, count} or null`);
    }
    const three = !!src && /** @type {any} */ (src.texture)?.isTexture === true;
    if (!three) this.#handBack(() => this.#cl.useGpuLights(/** @type {any} */ (src)));
    else check.int('useGpuLights count', src.count, 0, this.#cl.maxLights);
    this.#gpu = src && { ...src };
    this.#gpuHanded = null;
  }

  /** A three.js texture of GPU lights: its WebGLTexture now (three.js may re-create it). */
  #syncGpuTexture() {
    const g = this.#gpu;
    if (!g || !g.texture?.isTexture) return;
    const raw = /** @type {any} */ (this.#renderer).properties.get(g.texture).__webglTexture;
    if (!raw) throw new StateError('useGpuLights: the three.js texture has no WebGL texture yet (render into its render target, or upload it, before update())');
    if (raw !== this.#gpuHanded) { this.#cl.useGpuLights({ texture: raw, count: g.count }); this.#gpuHanded = raw; }
  }

  /**
   * Subtract an origin from light positions before they become float32 (large worlds); the
   * shading itself stays in three.js's view space.
   * @param {ArrayLike<number>} origin
   */
  setOrigin(origin) { this.#alive(); this.#cl.setOrigin(origin); }
  get origin() { return this.#cl.origin; }

  /**
   * Build this frame's lists for `camera` on the GPU: call it after moving the camera and right
   * before renderer.render(scene, camera), with the render target that render will draw into
   * already set. The grid follows the renderer's current viewport (size and pixel ratio). No
   * readback, no wait; when nothing changed no GL call is made.
   * @param {import('three').PerspectiveCamera} camera
   */
  update(camera) {
    this.#alive();
    const c = /** @type {any} */ (camera);
    if (!c || c.isPerspectiveCamera !== true) {
      throw new TypeError(`camera=${check.show(camera)}, must be a three.js PerspectiveCamera (the clusters need a perspective projection)`);
    }
    if (this.#gl.isContextLost()) return;
    if (c.matrixWorldAutoUpdate) c.updateWorldMatrix(true, false);
    const vp = this.#renderer.getCurrentViewport(this.#viewport);
    const cl = this.#cl, skipped = cl.info.framesSkipped;
    let ran = true;
    this.#handBack(() => {
      this.#syncGpuTexture();
      cl.resize(Math.max(1, vp.z), Math.max(1, vp.w));
      cl.update({ view: c.matrixWorldInverse.elements, projection: c.projectionMatrix.elements, near: c.near, far: c.far });
      ran = cl.info.framesSkipped === skipped;
    }, () => ran);
    this.#setUniforms(c);
  }

  /** @param {any} camera */
  #setUniforms(camera) {
    const u = this.#uniforms, values = /** @type {Record<string, any>} */ (this.#cl.uniforms), o = this.#cl.origin;
    for (const [name, v] of Object.entries(values)) {
      if (this.#textureNames.has(name)) u[name].value.sourceTexture = v;
      else u[name].value = v;
    }
    // Lights' space (world - origin) to view, and back, composed in float64.
    const V = camera.matrixWorldInverse.elements, W = camera.matrixWorld.elements;
    const toView = u[THREE_UNIFORMS.lightsToView].value, toLights = u[THREE_UNIFORMS.viewToLights].value;
    for (let k = 0; k < 16; k++) { toView[k] = V[k]; toLights[k] = W[k]; }
    for (let r = 0; r < 3; r++) {
      toView[12 + r] = V[12 + r] + V[r] * o[0] + V[4 + r] * o[1] + V[8 + r] * o[2];
      toLights[12 + r] = W[12 + r] - o[r];
    }
    u[THREE_UNIFORMS.count].value = this.#cl.lightCount;
  }

  /**
   * Which loop the patched materials run: 'clustered' (each fragment's cluster list) or 'all'
   * (every light, the brute-force reference). Changing it recompiles them.
   * @param {'clustered' | 'all'} loop
   */
  setLoop(loop) {
    this.#alive();
    const l = check.oneOf('loop', loop, /** @type {const} */ (['clustered', 'all']));
    if (l !== this.#loop) { this.#loop = l; this.#patcher.recompile(); }
  }
  get loop() { return this.#loop; }

  /** Async debug readback of the lists (README "API", readClusters); never stalls. */
  readClusters() {
    this.#alive();
    /** @type {ReturnType<ClusteredLighting['readClusters']> | undefined} */ let p;
    this.#handBack(() => { p = this.#cl.readClusters(); });
    return /** @type {ReturnType<ClusteredLighting['readClusters']>} */ (p);
  }

  /**
   * The module's object (README "API") for what the adapter does not wrap. GL calls made through
   * it bypass the adapter: call renderer.resetState() after them.
   * @returns {ClusteredLighting}
   */
  get core() { return this.#cl; }

  /** The module's info, and the adapter's: state mode, loop, patched materials, three.js revision. */
  get info() {
    return { ...this.#cl.info, three: { revision: REVISION, state: this.#state, loop: this.#loop, materials: this.#patcher.materials.length } };
  }

  get maxLights() { return this.#cl.maxLights; }
  get capacity() { return this.#cl.capacity; }
  get maskFormat() { return this.#cl.maskFormat; }
  /** True while the WebGL context is lost (update() then does nothing; everything is rebuilt on restore). */
  get contextLost() { return this.#gl.isContextLost(); }

  /**
   * Unpatch every material and delete every GL object of the module's. Idempotent; safe before
   * or after renderer.dispose().
   */
  dispose() {
    if (this.#disposed) return;
    this.#disposed = true;
    this.#patcher.unpatchAll();
    this.#gl.canvas.removeEventListener('webglcontextrestored', this.#onRestored);
    for (const name of this.#textureNames) {
      const t = this.#uniforms[name]?.value;
      if (t) { t.sourceTexture = null; t.dispose(); }
    }
    this.#handBack(() => this.#cl.dispose());
  }
}
