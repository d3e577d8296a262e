// The controls panel (lil-gui). Every controller edits a copy of the state and hands the change
// to app.set(); after any change the whole panel is refreshed from the state (a scene switch or
// an undone change alters other controls too). Costly controls apply when released.

import GUI from 'lil-gui';
import { SCENES } from './scenes/index.js';

const MODES = { 'GPU clustered (ours)': 'gpu', 'CPU-culled clustered (classic)': 'cpu', 'brute force (clShadeAll)': 'brute' };
const VIEWS = {
  'lit': 'lit', 'lights per cluster (heat map)': 'heat', 'depth slices': 'slices', 'overflowing clusters': 'overflow',
  'evaluated vs reaching': 'reach', 'difference image': 'diff',
};

/**
 * @param {Record<string, any>} state
 * @param {(partial: Record<string, any>) => void} set
 * @param {{resetCamera: () => void, copyLink: () => void}} actions
 */
export function createGui(state, set, actions) {
  const gui = new GUI({ title: 'webgl-clustered-lights' });
  /** @type {Record<string, any>} */ const ui = { ...state, log2Lights: Math.log2(state.lights), ...actions };
  /** Controllers by state key, for tests and refresh. @type {Record<string, any>} */ const byKey = {};

  /**
   * @param {any} folder @param {string} key @param {string} label @param {any[]} args
   * @param {'change' | 'finish'} when
   */
  function add(folder, key, label, args = [], when = 'finish') {
    const c = folder.add(ui, key, ...args).name(label);
    c.domElement.dataset.key = key;
    c[when === 'change' ? 'onChange' : 'onFinishChange']((/** @type {any} */ v) => set({ [key]: v }));
    byKey[key] = c;
    return c;
  }

  const scene = gui.addFolder('Scene');
  add(scene, 'scene', 'scene', [Object.fromEntries(Object.entries(SCENES).map(([k, s]) => [s.title, k]))]);
  add(scene, 'lights', 'lights (1 to 65,536)');
  const log = scene.add(ui, 'log2Lights', 0, 16, 0.01).name('lights (log₂ slider)');
  log.domElement.dataset.key = 'log2Lights';
  log.onChange((/** @type {number} */ v) => { ui.lights = Math.round(2 ** v); byKey.lights.updateDisplay(); });
  log.onFinishChange((/** @type {number} */ v) => set({ lights: Math.round(2 ** v) }));
  add(scene, 'falloff', 'range from', [{ 'radius (scene range ×)': 'radius', 'cut-off ε: √(I/ε)': 'cutoff' }]);
  add(scene, 'radius', 'radius ×', [0.05, 20, 0.01]);
  add(scene, 'cutoff', 'cut-off ε', [0.0001, 1, 0.0001]);
  add(scene, 'intensity', 'intensity ×', [0.01, 100, 0.01]);
  add(scene, 'spots', 'spot fraction', [0, 1, 0.01]);
  add(scene, 'seed', 'seed (lights)');
  add(scene, 'markers', 'light markers', [], 'change');

  const anim = gui.addFolder('Animation');
  add(anim, 'animate', 'animate', [], 'change');
  add(anim, 'speed', 'speed', [0, 10, 0.01], 'change');
  add(anim, 'gpuLights', 'motion on GPU (no CPU work per light)', [], 'change');

  const culling = gui.addFolder('Culling');
  add(culling, 'mode', 'mode', [MODES], 'change');
  add(culling, 'tile', 'tile size (px, 0 = auto)', [0, 512, 1]);
  add(culling, 'slices', 'depth slices (0 = auto)', [0, 256, 1]);
  add(culling, 'capacity', 'per-cluster capacity (0 = auto)', [0, 1021, 1]);
  add(culling, 'mask', 'mask format', [['auto', 'float', 'rgba8']], 'change');

  const view = gui.addFolder('View');
  add(view, 'view', 'debug view', [VIEWS], 'change');
  add(view, 'reach', 'evaluated vs reaching shows', [['ratio', 'evaluated', 'reach']], 'change');
  add(view, 'heatMax', 'heat map top', [1, 1024, 1], 'change');
  add(view, 'grid', 'tile grid overlay', [], 'change');
  add(view, 'volumes', 'light volume outlines', [], 'change');
  add(view, 'exposure', 'exposure', [0.01, 100, 0.01], 'change');
  add(view, 'res', 'resolution scale', [0.1, 2, 0.05]);

  const cam = gui.addFolder('Camera');
  add(cam, 'cam', 'controls', [{ 'orbit (drag, wheel, WASD)': 'orbit', 'fly (drag looks, WASD/QE)': 'fly' }], 'change');
  add(cam, 'fov', 'field of view (°)', [10, 150, 1], 'change');
  cam.add(ui, 'resetCamera').name('reset camera to the scene view');
  cam.add(ui, 'copyLink').name('copy link to this view');
  cam.close();

  function refresh() {
    Object.assign(ui, state, { log2Lights: Math.log2(state.lights) });
    for (const c of gui.controllersRecursive()) c.updateDisplay();
    byKey.radius.show(state.falloff === 'radius');
    byKey.cutoff.show(state.falloff === 'cutoff');
    byKey.reach.show(state.view === 'reach');
    byKey.heatMax.show(state.view === 'heat' || state.view === 'reach');
    byKey.speed.enable(state.animate);
  }
  refresh();
  if (window.innerWidth < 700) gui.close();
  return { gui, refresh, byKey };
}
