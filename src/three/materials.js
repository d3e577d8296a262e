// Patching three.js materials: onBeforeCompile rewrites the fragment template (shader.js) and
// adds the shared uniforms, customProgramCacheKey keeps the patched programs apart from the
// plain ones (and from another configuration's chunk). A hook the material already had is
// chained (it runs first) and given back by unpatch(). Patched materials are held weakly: a
// material the application drops is not kept alive (material.dispose() only frees its GPU
// programs in three.js; the material stays patched for its next use).

import { show } from '../check.js';
import { digest, patchFragment } from './shader.js';

/** Materials whose templates walk lights_fragment_begin with an RE_Direct. */
const LIT = ['isMeshStandardMaterial', 'isMeshPhongMaterial', 'isMeshLambertMaterial', 'isMeshToonMaterial'];

/** Which patcher owns a material (one at a time). @type {WeakMap<object, object>} */
const owners = new WeakMap();

/**
 * @typedef {object} PatchSource what the patch reads at compile time
 * @property {() => string} chunk the forward chunk of the current configuration (cl.glsl)
 * @property {() => boolean} all brute-force loop instead of the clusters
 * @property {() => Record<string, {value: unknown}>} uniforms shared uniform objects
 * @property {() => string} lightsFragmentBegin three.js's ShaderChunk.lights_fragment_begin
 */

/**
 * Every material below `target` (a material, an array of them, or an Object3D whose meshes'
 * materials are taken, array materials included).
 * @param {any} target @returns {any[]}
 */
function materialsOf(target) {
  if (Array.isArray(target)) return target.flatMap(materialsOf);
  if (target && target.isMaterial) return [target];
  if (target && target.isObject3D) {
    /** @type {Set<any>} */ const found = new Set();
    target.traverse((/** @type {any} */ o) => {
      for (const m of Array.isArray(o.material) ? o.material : o.material ? [o.material] : []) if (LIT.some((k) => m[k])) found.add(m);
    });
    return [...found];
  }
  throw new TypeError(`patch target=${show(target)}, must be a three.js material, an array of materials or an Object3D`);
}

/**
 * The patcher of one ClusteredLights.
 * @param {PatchSource} src
 */
export function createPatcher(src) {
  /** @type {WeakMap<any, {onBeforeCompile: any, customProgramCacheKey: any, own: {obc: boolean, key: boolean}, ref: WeakRef<any>}>} */
  const patched = new WeakMap();
  /** @type {Set<WeakRef<any>>} */ const refs = new Set();
  const owner = {};
  /** The patched materials still alive. */
  const live = () => [...refs].map((r) => r.deref() ?? (refs.delete(r), null)).filter(Boolean);

  /** @param {any} m */
  function check(m) {
    if (!LIT.some((k) => m[k])) {
      throw new TypeError(`material ${m.type || show(m)} "${m.name || ''}": only MeshStandardMaterial, MeshPhysicalMaterial, MeshPhongMaterial, ` +
        'MeshLambertMaterial and MeshToonMaterial shade lights');
    }
    const o = owners.get(m);
    if (o && o !== owner) throw new Error(`material ${m.type} "${m.name || ''}" is patched by another ClusteredLights: unpatch it there first`);
  }

  /** @param {any} m */
  function patchOne(m) {
    if (patched.has(m)) return;
    const prev = { onBeforeCompile: m.onBeforeCompile, customProgramCacheKey: m.customProgramCacheKey };
    const own = { obc: Object.prototype.hasOwnProperty.call(m, 'onBeforeCompile'), key: Object.prototype.hasOwnProperty.call(m, 'customProgramCacheKey') };
    m.onBeforeCompile = function (/** @type {any} */ shader, /** @type {any} */ renderer) {
      prev.onBeforeCompile.call(this, shader, renderer);
      shader.fragmentShader = patchFragment(shader.fragmentShader, src.lightsFragmentBegin(), src.chunk(), src.all());
      Object.assign(shader.uniforms, src.uniforms());
    };
    m.customProgramCacheKey = function () {
      return `${prev.customProgramCacheKey.call(this)}|webgl-clustered-lights:${digest(src.chunk())}:${src.all() ? 'all' : 'clustered'}`;
    };
    const ref = new WeakRef(m);
    refs.add(ref);
    patched.set(m, { ...prev, own, ref });
    owners.set(m, owner);
    m.needsUpdate = true;
  }

  /** @param {any} m @param {boolean} recompile */
  function unpatchOne(m, recompile) {
    const p = patched.get(m);
    if (!p) return;
    for (const [k, had, v] of /** @type {const} */ ([['onBeforeCompile', p.own.obc, p.onBeforeCompile], ['customProgramCacheKey', p.own.key, p.customProgramCacheKey]])) {
      if (had) m[k] = v; else delete m[k];
    }
    refs.delete(p.ref);
    patched.delete(m);
    owners.delete(m);
    if (recompile) m.needsUpdate = true;
  }

  return {
    /** @param {any} target */
    patch(target) {
      const list = materialsOf(target);
      list.forEach(check); // all checked before any is patched
      list.forEach(patchOne);
      return list.length;
    },
    /** @param {any} target */
    unpatch(target) { for (const m of materialsOf(target)) unpatchOne(m, true); },
    /** Recompile every patched material (the chunk or the loop changed). */
    recompile() { for (const m of live()) m.needsUpdate = true; },
    /** @param {any} m */
    has(m) { return patched.has(m); },
    /** The patched materials (alive). */
    get materials() { return live(); },
    unpatchAll() { for (const m of live()) unpatchOne(m, true); },
  };
}
