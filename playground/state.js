// Every control of the playground in one schema: its default, its allowed values, and how it is
// written in the URL. The URL holds every control, so a link reproduces a view exactly; values
// that are wrong in a URL are replaced by their default and reported in plain words.

import { DEFAULT_OPTIONS } from 'webgl-clustered-lights';
import { SCENES } from './scenes/index.js';

/**
 * @typedef {{type: 'int' | 'num', min: number, max: number, def: number | ((scene: string) => number)}} NumSpec
 * @typedef {{type: 'enum', values: string[], def: string | ((scene: string) => string)}} EnumSpec
 * @typedef {{type: 'bool', def: boolean}} BoolSpec
 * @typedef {{type: 'vec3', def: number[] | ((scene: string) => number[])}} VecSpec
 * @typedef {NumSpec | EnumSpec | BoolSpec | VecSpec} Spec
 */

/** @param {string} key @returns {(scene: string) => any} */
const fromScene = (key) => (scene) => /** @type {any} */ (SCENES[scene].defaults)[key];

/** @type {Record<string, Spec>} */
export const SCHEMA = {
  scene: { type: 'enum', values: Object.keys(SCENES), def: 'plaza' },
  lights: { type: 'int', min: 1, max: 65536, def: fromScene('lights') },
  falloff: { type: 'enum', values: ['radius', 'cutoff'], def: 'radius' },
  radius: { type: 'num', min: 0.05, max: 20, def: 1 },
  cutoff: { type: 'num', min: 1e-4, max: 1, def: 0.0625 },
  intensity: { type: 'num', min: 0.01, max: 100, def: 1 },
  spots: { type: 'num', min: 0, max: 1, def: fromScene('spots') },
  animate: { type: 'bool', def: true },
  speed: { type: 'num', min: 0, max: 10, def: 1 },
  gpuLights: { type: 'bool', def: false },
  markers: { type: 'bool', def: true },
  seed: { type: 'int', min: 0, max: 2 ** 31 - 1, def: 1234 },
  mode: { type: 'enum', values: ['gpu', 'cpu', 'brute'], def: 'gpu' },
  // The library's defaults (docs/guide.md, "Choosing options"): 0 is 'auto' for the tile size, the
  // slices and the record capacity; 1,021 is the capacity every WebGL2 device allows.
  tile: { type: 'int', min: 0, max: 512, def: 0 },
  slices: { type: 'int', min: 0, max: 256, def: DEFAULT_OPTIONS.slices === 'auto' ? 0 : DEFAULT_OPTIONS.slices },
  capacity: { type: 'int', min: 0, max: 1021, def: 0 },
  mask: { type: 'enum', values: ['auto', 'float', 'rgba8'], def: 'auto' },
  view: { type: 'enum', values: ['lit', 'heat', 'slices', 'overflow', 'reach', 'diff'], def: 'lit' },
  reach: { type: 'enum', values: ['ratio', 'evaluated', 'reach'], def: 'ratio' },
  heatMax: { type: 'int', min: 1, max: 1024, def: 64 },
  grid: { type: 'bool', def: false },
  volumes: { type: 'bool', def: false },
  exposure: { type: 'num', min: 0.01, max: 100, def: fromScene('exposure') },
  res: { type: 'num', min: 0.1, max: 2, def: 0.5 },
  cam: { type: 'enum', values: ['orbit', 'fly'], def: fromScene('cam') },
  target: { type: 'vec3', def: fromScene('target') },
  dist: { type: 'num', min: 0.01, max: 1000, def: fromScene('dist') },
  yaw: { type: 'num', min: -1e6, max: 1e6, def: fromScene('yaw') },
  pitch: { type: 'num', min: -1.57, max: 1.57, def: fromScene('pitch') },
  fov: { type: 'num', min: 10, max: 150, def: fromScene('fov') },
};

/** Keys a scene switch resets to the new scene's defaults. */
export const SCENE_KEYS = ['lights', 'spots', 'exposure', 'cam', 'target', 'dist', 'yaw', 'pitch', 'fov'];

/** @param {Spec} s @param {string} scene */
export function defaultOf(s, scene) {
  const d = typeof s.def === 'function' ? s.def(scene) : s.def;
  return Array.isArray(d) ? d.slice() : d;
}

/** @param {string} scene @returns {Record<string, any>} */
export function defaults(scene) {
  /** @type {Record<string, any>} */ const out = {};
  for (const [k, s] of Object.entries(SCHEMA)) out[k] = defaultOf(s, scene);
  return out;
}

/**
 * Check one value against its spec. Returns the value in its type, or throws a RangeError in
 * plain words.
 * @param {string} key @param {any} v
 */
export function coerce(key, v) {
  const s = SCHEMA[key];
  if (!s) throw new RangeError(`unknown setting "${key}"`);
  if (s.type === 'bool') {
    if (v === true || v === '1' || v === 'true' || v === 'on') return true;
    if (v === false || v === '0' || v === 'false' || v === 'off') return false;
    throw new RangeError(`${key}=${JSON.stringify(v)} must be 1 or 0`);
  }
  if (s.type === 'enum') {
    if (!s.values.includes(v)) throw new RangeError(`${key}=${JSON.stringify(v)} must be one of ${s.values.join(', ')}`);
    return v;
  }
  if (s.type === 'vec3') {
    const a = typeof v === 'string' ? v.split(',').map(Number) : Array.from(v, Number);
    if (a.length !== 3 || !a.every(Number.isFinite)) throw new RangeError(`${key}=${JSON.stringify(v)} must be three numbers x,y,z`);
    return a;
  }
  const n = typeof v === 'string' && v.trim() === '' ? NaN : Number(v);
  if (!Number.isFinite(n) || n < s.min || n > s.max || (s.type === 'int' && !Number.isInteger(n))) {
    throw new RangeError(`${key}=${JSON.stringify(v)} must be ${s.type === 'int' ? 'a whole number' : 'a number'} from ${s.min} to ${s.max}`);
  }
  return n;
}

/**
 * State from a query string: the scene first (other defaults depend on it), then each key.
 * Also the deterministic mode: frames (fixed clock, t = frames/60 s) and nothing else.
 * @param {string} search
 * @returns {{state: Record<string, any>, frames: number | null, warnings: string[]}}
 */
export function parseUrl(search) {
  const q = new URLSearchParams(search);
  const warnings = [];
  let scene = 'plaza';
  if (q.has('scene')) {
    try { scene = coerce('scene', q.get('scene')); } catch (e) { warnings.push(`${/** @type {Error} */ (e).message}; using plaza`); }
  }
  const state = defaults(scene);
  state.scene = scene;
  for (const [k, v] of q) {
    if (k === 'scene' || k === 'frames') continue;
    if (!SCHEMA[k]) { warnings.push(`the URL parameter "${k}" is not a playground setting (ignored)`); continue; }
    try { state[k] = coerce(k, v); } catch (e) { warnings.push(`${/** @type {Error} */ (e).message}; using ${state[k]}`); }
  }
  let frames = null;
  if (q.has('frames')) {
    const f = Number(q.get('frames'));
    if (Number.isInteger(f) && f >= 1 && f <= 100000) frames = f;
    else warnings.push(`frames=${JSON.stringify(q.get('frames'))} must be a whole number from 1 to 100000; running in real time`);
  }
  return { state, frames, warnings };
}

/** @param {number} x */
const short = (x) => String(Math.round(x * 1e4) / 1e4);

/**
 * Query string holding every control (and the deterministic frames count, if any).
 * @param {Record<string, any>} state @param {number | null} frames
 */
export function toUrl(state, frames) {
  const q = new URLSearchParams();
  for (const [k, s] of Object.entries(SCHEMA)) {
    const v = state[k];
    if (s.type === 'bool') q.set(k, v ? '1' : '0');
    else if (s.type === 'vec3') q.set(k, v.map(short).join(','));
    else if (s.type === 'num') q.set(k, short(v));
    else q.set(k, String(v));
  }
  if (frames !== null) q.set('frames', String(frames));
  return `?${q.toString().replaceAll('%2C', ',')}`;
}
