// What a bench run measures: the case list of the tiny (test), quick and full runs. Cases come in
// groups that share scene, light count, cut-off and resolution; a group runs in one page, its
// methods interleaved frame by frame, after the group's physically based reference image. Sizes and budgets are chosen for software WebGL
// (SwiftShader): brute force at 4,096 lights and 320x180 takes about 20 s per frame here.

/** The plaza's nearest visible surface is 14 m deep, so slices start at 10 m instead of far/500 = 0.4 m. */
const SLICE_NEAR = { plaza: 10, street: null, indoor: null, 'boxes-1': null, 'boxes-2': null, 'boxes-3': null };

/**
 * The "skip what a scene doesn't need" items (issue 7), each measured against the head (the
 * defaults, with the depth pre-pass) with everything else equal, in the same page: library
 * options, plus page switches (general: cl.glsl in a fixed program instead of createForwardProgram's variants; still:
 * the camera does not move, so update() skips; prepass false: no depth given).
 */
export const VARIANTS = {
  'no depth': { prepass: false },
  'depth behind': { depthCulling: 'behind' },
  'occupancy off': { occupancy: false },
  'general chunk': { general: true },
  'lod 2 px': { lodPixels: 2 },
  'lod 4 px': { lodPixels: 4 },
  'lod 8 px': { lodPixels: 8 },
  'unchanged frames': { still: true },
};

/** The items measured on the plaza and street views (8 px LOD only where lights are small). */
export const SKIP_ITEMS = Object.keys(VARIANTS).filter((k) => k !== 'lod 8 px');

/** Ours with the general chunk (one fixed program) as well: quoted beside the other engines too. */
export const TUNED = 'general chunk';

/**
 * The head again, every pass and the forward draw between gl.finish() brackets (the library's
 * gpuTimers: 'finish', as `npm run profile`): the culling passes' share of the frame in browsers
 * without timer queries (Firefox, WebKit). The brackets stall the pipeline, so its frame time is
 * not quoted beside the others; its split is.
 */
export const PASS_SPLIT = 'pass split';

/**
 * Our configurations, named. 'head' is the one every ratio quotes: createClusteredLighting(gl)
 * with no option at all, fed the module's depth pre-pass, as the README's first example does.
 * 'nodepth' is the same without the pre-pass (what an application that gives no depth gets).
 * The rest is the grid sweep: hand-picked tile sizes (for 320x180, scaled with the width unless
 * `unscaled`) and slices against the defaults' own choices; 'old' is the hand-tuned grid the
 * benchmark quoted before the defaults were made fast (12 px, 48 slices from 10 m, 126 lights
 * per cluster, no depth).
 * @type {Record<string, {tileSize?: number, slices?: number, sliceNear?: 'scene' | null, capacity?: number, maskFormat?: string, prepass: boolean, unscaled?: boolean}>}
 */
export const GRIDS = {
  head: { prepass: true },
  nodepth: { prepass: false },
  rgba8: { maskFormat: 'rgba8', prepass: true },
  t8: { tileSize: 8, prepass: true },
  t12: { tileSize: 12, prepass: true },
  t16: { tileSize: 16, prepass: true },
  t24: { tileSize: 24, prepass: true },
  t32: { tileSize: 32, prepass: true },
  s16: { slices: 16, prepass: true },
  s32: { slices: 32, prepass: true },
  s128: { slices: 128, prepass: true },
  old: { tileSize: 12, slices: 48, sliceNear: 'scene', capacity: 126, maskFormat: 'float', prepass: false },
};

/**
 * three.js puts every light in fragment uniforms: 1,024 lights already fail to link (measured by
 * every run), so larger counts are not tried. Babylon.js and PlayCanvas run at every count and
 * report their own limits (the page says why a count is not supported).
 */
const SKIP = { three: 1024 };
/**
 * In Firefox (Mesa llvmpipe) three.js's 1,024-light program does not fail: its compilation ran
 * for over 6 minutes without finishing (measured once), so Firefox runs three.js at 256 only.
 */
const FIREFOX_THREE_MAX = 256;

/**
 * @param {string} grid @param {string} scene @param {number} width
 */
function gridOf(grid, scene, width) {
  const g = GRIDS[/** @type {keyof typeof GRIDS} */ (grid)];
  const tileSize = g.tileSize === undefined || g.unscaled ? g.tileSize : Math.max(1, Math.round((g.tileSize * width) / 320));
  const sliceNear = g.sliceNear === 'scene' ? SLICE_NEAR[/** @type {'plaza'} */ (scene)] : g.sliceNear;
  // Unset fields stay undefined: the page leaves them to the library's defaults.
  return { name: grid, tileSize, slices: g.slices, sliceNear, capacity: g.capacity, maskFormat: g.maskFormat, prepass: g.prepass };
}

/**
 * One group: the methods to interleave at one scene / light count / eps / resolution.
 * @param {{scene: string, lights: number, eps: number | null, width: number, height: number, tag: string}} g
 * @param {{grids?: string[], cpu?: boolean, brute?: boolean, engines?: string[], variants?: string[], threeVariants?: string[], split?: boolean, retime?: boolean}} m
 *   split: also the head with every pass and the forward draw between gl.finish() brackets (PASS_SPLIT);
 *   retime: time the head and the peers again in a second page, each keeping its faster page (retimed)
 */
function group(g, m) {
  /** @type {any[]} */ const cases = [];
  for (const grid of m.grids || ['head']) cases.push({ ...g, page: 'ours', method: 'gpu-clustered', grid: gridOf(grid, g.scene, g.width), variant: null });
  for (const v of m.variants || []) cases.push({ ...g, page: 'ours', method: 'gpu-clustered', grid: gridOf('head', g.scene, g.width), variant: { name: v, ...VARIANTS[/** @type {keyof typeof VARIANTS} */ (v)] } });
  if (m.split) cases.push({ ...g, page: 'ours', method: 'gpu-clustered', grid: gridOf('head', g.scene, g.width), variant: { name: PASS_SPLIT }, profile: true });
  if (m.cpu) cases.push({ ...g, page: 'ours', method: 'cpu-clustered', grid: gridOf('head', g.scene, g.width) });
  if (m.brute) cases.push({ ...g, page: 'ours', method: 'brute-force', grid: gridOf('head', g.scene, g.width) });
  for (const e of m.engines || []) {
    const max = SKIP[/** @type {'three'} */ (e)];
    if (g.scene !== 'plaza') continue;
    // three.js + ours (the adapter) runs on ours' head grid, so the two rows differ by three.js only.
    const grid = e === THREE_OURS ? gridOf('head', g.scene, g.width) : null;
    cases.push({ ...g, page: e === PLAYCANVAS_ISQ ? 'playcanvas' : e, method: e, grid, skip: max !== undefined && g.lights > max ? `not run: three.js failed to link at ${max} lights (its uniforms hold every light)` : null });
  }
  for (const v of m.threeVariants || []) cases.push({ ...g, page: THREE_OURS, method: THREE_OURS, grid: gridOf('head', g.scene, g.width), variant: { name: v, ...THREE_VARIANTS[/** @type {keyof typeof THREE_VARIANTS} */ (v)] } });
  return { key: `${g.tag}/${g.scene}/${g.lights}/${g.eps ?? 'scene'}/${g.width}x${g.height}`, ...g, cases, noReference: /** @type {string | null} */ (null), retime: !!m.retime };
}

/**
 * The rows a target judges, the head and the peers it is judged against, are timed again in a
 * second page of their own (timing only: no reference, no lists, no image), and each keeps the
 * frames of its faster page (bench/record.mjs fasterPage). In SwiftShader about one compiled
 * program in four runs 30-50 % slower for its whole life, by chance, and which one changes from
 * page to page (docs/benchmark.md "Noise between instances"), so one page's median can be a slow
 * instance's; a peer's as well as ours. Every method so timed gets the same two chances.
 * @param {{method: string, grid?: {name?: string} | null, variant?: any}} c a planned case
 */
export function retimed(c) {
  return isHead(c) || ['babylon', 'playcanvas', PLAYCANVAS_ISQ].includes(c.method);
}

/**
 * Is the case ours as every ratio quotes it: the defaults, with the depth pre-pass (GRIDS.head),
 * no variant?
 * @param {{method: string, grid?: {name?: string} | null, variant?: any}} c
 */
export function isHead(c) {
  return c.method === 'gpu-clustered' && c.grid?.name === 'head' && !c.variant;
}

/** The three.js adapter's method: three.js's renderer and material, the module's lists (bench/pages/threeOurs.js). */
const THREE_OURS = 'three-ours';
/** The adapter's two ways of keeping three.js's GL state cache true after update(), measured side by side. */
const THREE_VARIANTS = { 'state restore': { state: 'restore' } };
/** PlayCanvas with LIGHTFALLOFF_INVERSESQUARED, its physically based falloff (the same family as ours). */
const PLAYCANVAS_ISQ = 'playcanvas-isq';
const ENGINES = ['babylon', 'playcanvas', PLAYCANVAS_ISQ, 'three', THREE_OURS];
const R = { width: 320, height: 180 };
const halvings = (/** @type {number} */ k) => Array.from({ length: k }, (_, i) => 1 / 16 / 2 ** i);
/**
 * Issue 7's rows: the canonical plaza view and a deep street view (most depth to cull), 4,096
 * lights; and, since light LOD matters only where lights are small on screen, 16,384 plaza lights
 * of range 1 m (eps 1), 2-8 px wide from here.
 */
const skipGroups = () => [
  ...['plaza', 'street'].map((scene) => group({ scene, lights: 4096, eps: 1 / 16, ...R, tag: 'skip' }, { variants: SKIP_ITEMS })),
  group({ scene: 'plaza', lights: 16384, eps: 1, ...R, tag: 'skip' }, { variants: ['lod 2 px', 'lod 4 px', 'lod 8 px'] }),
];

/**
 * The run plan.
 * @param {'tiny' | 'quick' | 'full'} mode @param {string} [browser] 'firefox' skips what stalls there
 */
export function makePlan(mode, browser = 'chromium') {
  const plan = planFor(mode);
  if (browser === 'firefox') {
    for (const g of plan.groups) for (const c of g.cases) {
      if (c.method === 'three' && c.lights > FIREFOX_THREE_MAX) c.skip = 'not run: in Firefox three.js\'s 1,024-light program compiled for over 6 minutes without finishing';
    }
  }
  return plan;
}

/** @param {'tiny' | 'quick' | 'full'} mode */
function planFor(mode) {
  /** @type {any[]} */ const groups = [];
  if (mode === 'tiny') {
    const t = { scene: 'plaza', lights: 32, eps: 1 / 16, width: 128, height: 72, tag: 'tiny' };
    groups.push(group(t, { grids: ['head', 'nodepth'], variants: [TUNED], split: true, cpu: true, brute: true, engines: ENGINES, retime: true }));
    groups.push(group({ ...t, scene: 'indoor', eps: null }, { grids: ['head'] }));
    groups.push(group({ ...t, scene: 'street', tag: 'skip' }, { variants: SKIP_ITEMS }));
    groups.push(group({ ...t, tag: 'three-state' }, { engines: [THREE_OURS], threeVariants: ['state restore'] }));
    return { mode, protocol: { warmup: 2, frames: 5, minFrames: 5, budgetMs: 300 }, groups, checkBuckets: true };
  }
  if (mode === 'quick') {
    // About 6 minutes on 2 cores; brute force at 4,096 lights is 5 frames of ~5.6 s.
    for (const n of [1024, 4096]) groups.push(group({ scene: 'plaza', lights: n, eps: 1 / 16, ...R, tag: 'lights' }, { grids: ['head', 'nodepth', 'old'], variants: [TUNED], cpu: true, brute: true, engines: ENGINES }));
    groups.push(group({ scene: 'plaza', lights: 256, eps: 1 / 16, ...R, tag: 'lights' }, { engines: ['three', THREE_OURS] }));
    groups.push(group({ scene: 'indoor', lights: 1024, eps: null, ...R, tag: 'lights' }, { cpu: true }));
    groups.push(group({ scene: 'plaza', lights: 1024, eps: 1 / 64, ...R, tag: 'eps' }, {}));
    groups.push(...skipGroups());
    // three.js + ours beside ours alone from 256 to 16,384 lights: does the adapter add CPU work per light?
    for (const n of [256, 1024, 4096, 16384]) groups.push(group({ scene: 'plaza', lights: n, eps: 1 / 16, ...R, tag: 'three' }, { engines: [THREE_OURS] }));
    return { mode, groups, checkBuckets: false, protocol: { warmup: 3, frames: 30, minFrames: 5, budgetMs: 2500 } };
  }
  const counts = [256, 1024, 4096, 16384, 65536];
  for (const n of counts) {
    const g = group({ scene: 'plaza', lights: n, eps: 1 / 16, ...R, tag: 'lights' }, { grids: ['head', 'nodepth', 'rgba8', 'old'], variants: [TUNED], cpu: true, brute: n <= 4096, engines: ENGINES, retime: true });
    groups.push(g);
  }
  // Brute force at 16,384 lights is ~80 s a frame at 320x180 here: measured at 160x90 instead, with ours beside it.
  const low = group({ scene: 'plaza', lights: 16384, eps: 1 / 16, width: 160, height: 90, tag: 'lowres' }, { cpu: true, brute: true });
  groups.push(low);
  for (const n of counts.slice(0, 4)) {
    const g = group({ scene: 'indoor', lights: n, eps: null, ...R, tag: 'lights' }, { cpu: true, brute: n <= 1024 });
    // Every light shaded at every pixel with no range: ~30 minutes here at 16,384 indoor lights.
    if (n > 4096) g.noReference = 'no reference image: the physical reference of 16,384 indoor lights takes ~30 min here';
    groups.push(g);
  }
  // Seeded random box scenes, mixed point and spot lights (scenes/boxes.js): how tight the lists are on scenes nobody tuned for.
  for (const seed of [1, 2, 3]) groups.push(group({ scene: `boxes-${seed}`, lights: 2048, eps: null, ...R, tag: 'boxes' }, { grids: ['head', 'nodepth'] }));
  // Cut-off sweep (1,024 plaza lights): range = sqrt(1 / eps); two grids, the CPU culler, brute force.
  for (const eps of halvings(5).slice(1)) groups.push(group({ scene: 'plaza', lights: 1024, eps, ...R, tag: 'eps' }, { grids: ['head', 'nodepth'], cpu: true, brute: true }));
  groups.push(...skipGroups());
  // The adapter's state hand-back: renderer.resetState() against the exact restore, every frame moving.
  groups.push(group({ scene: 'plaza', lights: 4096, eps: 1 / 16, ...R, tag: 'three-state' }, { engines: [THREE_OURS], threeVariants: ['state restore'] }));
  groups.push(group({ scene: 'plaza', lights: 4096, eps: 1 / 16, ...R, tag: 'grid' }, { grids: ['head', 't8', 't12', 't16', 't24', 't32', 's16', 's32', 's128', 'old'] }));
  // The headline light count at the canonical 1280x720 (no brute force: ~3 minutes a frame here).
  const hd = group({ scene: 'plaza', lights: 4096, eps: 1 / 16, width: 1280, height: 720, tag: 'hd' }, { grids: ['head', 'nodepth'], variants: [TUNED], split: true, cpu: true, engines: ['babylon', 'playcanvas', PLAYCANVAS_ISQ], retime: true });
  hd.noReference = 'no reference image at 1280x720 (the physical reference takes ~8 min there); see the 320x180 rows for errors';
  groups.push(hd);
  return { mode, groups, checkBuckets: false, protocol: { warmup: 10, frames: 40, minFrames: 5, budgetMs: 8000 } };
}
