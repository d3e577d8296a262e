// The package as an application gets it: `npm pack` (of the dist/ that `npm test` has just built),
// the tarball installed into a scratch project together with its dependencies (from the npm
// cache when they are there) and the repository's TypeScript. Then, from that project only:
//   - a strict TypeScript file that uses the whole documented API type-checks, and assigning a
//     read-only member is an error (bundler and NodeNext module resolution);
//   - the two entries export exactly the names the README's tables document, and importing them
//     in Node touches no WebGL, DOM or canvas global;
//   - the README's import-map page runs the README example from node_modules/ in Chromium.
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import { serve } from './engines/server.mjs';
import { WATCH_GL, frames, lastFrame, launchChromium, watchProblems } from './helpers/pages.js';

const ROOT = fileURLToPath(new URL('..', import.meta.url));
const PKG = JSON.parse(fs.readFileSync(path.join(ROOT, 'package.json'), 'utf8'));
const README = fs.readFileSync(path.join(ROOT, 'README.md'), 'utf8');
/** @type {string} */ let app;

/** The first column's names of the table under a README heading (`name(args)` gives name). @param {string} heading */
function documented(heading) {
  const at = README.indexOf(`\n${heading}\n`);
  if (at < 0) throw new Error(`README has no heading "${heading}"`);
  const section = README.slice(at + heading.length + 2).split(/\n#{2,3} /)[0];
  return [...section.matchAll(/^\| `([A-Za-z_$][\w$]*)[^`]*` \|/gm)].map((m) => m[1]);
}
const MAIN = documented('### Exports'), REFERENCE = documented('### The reference');
const TYPES = [...README.slice(README.indexOf('\n### Types\n')).split(/\n### The reference\n/)[0].matchAll(/^\| `(\w+)` \| `(webgl-clustered-lights(?:\/reference)?)` \|/gm)]
  .map((m) => ({ name: m[1], entry: m[2] }));

/** @param {string} cmd @param {string[]} args @param {string} cwd */
const run = (cmd, args, cwd) => execFileSync(cmd, args, { cwd, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });

beforeAll(() => {
  if (!fs.existsSync(path.join(ROOT, 'dist/webgl-clustered-lights.js'))) throw new Error('dist/ is missing: npm test builds it first (or run npm run build)');
  const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'cl-package-'));
  // --ignore-scripts: the dist/ under test is the one npm test built (prepack would rebuild it under the other tests' feet)
  const packed = JSON.parse(run('npm', ['pack', '--json', '--ignore-scripts', '--pack-destination', tmp], ROOT))[0];
  app = path.join(tmp, 'app');
  fs.mkdirSync(app);
  fs.writeFileSync(path.join(app, 'package.json'), JSON.stringify({ name: 'scratch-app', version: '1.0.0', private: true, type: 'module' }, null, 2));
  run('npm', ['install', '--prefer-offline', '--no-audit', '--no-fund', path.join(tmp, packed.filename), `typescript@${PKG.devDependencies.typescript}`], app);
}, 240_000);

describe('the packed package', () => {
  test('ships its dependencies, LICENSE, CHANGELOG, the docs and the examples', () => {
    const installed = path.join(app, 'node_modules/webgl-clustered-lights');
    for (const f of ['LICENSE', 'CHANGELOG.md', 'README.md', 'docs/guide.md', 'examples/minimal.js', 'dist/types/src/index.d.ts', 'dist/types/src/reference/index.d.ts']) {
      expect(fs.existsSync(path.join(installed, f)), f).toBe(true);
    }
    expect(fs.readFileSync(path.join(installed, 'LICENSE'), 'utf8')).toMatch(/^MIT License/);
    expect(PKG.license).toBe('MIT');
    expect(fs.readFileSync(path.join(installed, 'CHANGELOG.md'), 'utf8')).toMatch(new RegExp(`^## ${PKG.version.replace(/\./g, '\\.')}\\b`, 'm'));
    for (const dep of Object.keys(PKG.dependencies)) expect(fs.existsSync(path.join(app, 'node_modules', dep, 'package.json')), dep).toBe(true);
  });

  test('in Node: the entries export exactly the names the README documents, and importing them touches no WebGL', () => {
    expect(MAIN.length).toBeGreaterThan(10);
    expect(REFERENCE.length).toBeGreaterThan(20);
    const script = `
      const touched = [];
      for (const name of ['WebGL2RenderingContext', 'WebGLRenderingContext', 'HTMLCanvasElement', 'OffscreenCanvas', 'document', 'window']) {
        Object.defineProperty(globalThis, name, { configurable: true, get() { touched.push(name); return undefined; } });
      }
      const main = await import('webgl-clustered-lights');
      const ref = await import('webgl-clustered-lights/reference');
      const out = { touched: [...touched], main: Object.keys(main), reference: Object.keys(ref) };
      out.range = main.rangeForIntensity(1, 1 / 16);
      out.packed = Array.from(main.packLights([{ position: [1, 2, 3], range: 4 }]));
      try { main.createClusteredLighting({}); } catch (e) { out.error = e.name + ': ' + e.message; }
      console.log(JSON.stringify(out));`;
    const out = JSON.parse(run('node', ['--input-type=module', '-e', script], app));
    expect(out.touched).toEqual([]);
    expect([...out.main].sort()).toEqual([...MAIN].sort());
    expect([...out.reference].sort()).toEqual([...REFERENCE].sort());
    expect(out.range).toBe(4);
    expect(out.packed.slice(0, 4)).toEqual([1, 2, 3, 4]);
    expect(out.packed.length).toBe(12);
    expect(out.error).toMatch(/^TypeError: gl=.*, must be a WebGL2RenderingContext/);
  });

  test('the declared types: exactly the README\'s, and a strict TypeScript file over the whole API type-checks', () => {
    expect(TYPES.length).toBeGreaterThan(15);
    const declared = (file) => [...fs.readFileSync(path.join(app, 'node_modules/webgl-clustered-lights/dist/types/src', file), 'utf8').matchAll(/^export type (\w+)/gm)].map((m) => m[1]).sort();
    expect(declared('types.d.ts')).toEqual(TYPES.filter((t) => t.entry === 'webgl-clustered-lights').map((t) => t.name).sort());
    expect(declared('reference/types.d.ts')).toEqual(TYPES.filter((t) => t.entry.endsWith('/reference')).map((t) => t.name).sort());
    fs.writeFileSync(path.join(app, 'consumer.ts'), consumerSource());
    const base = { strict: true, noEmit: true, target: 'ES2022', lib: ['ES2022', 'DOM', 'DOM.Iterable'], skipLibCheck: false, types: [] };
    for (const [name, resolution] of [['tsconfig.bundler.json', { module: 'ESNext', moduleResolution: 'Bundler' }], ['tsconfig.node.json', { module: 'NodeNext', moduleResolution: 'NodeNext' }]]) {
      fs.writeFileSync(path.join(app, name), JSON.stringify({ compilerOptions: { ...base, ...resolution }, files: ['consumer.ts'] }, null, 2));
      let output = '';
      try { run(path.join(app, 'node_modules/.bin/tsc'), ['-p', name], app); } catch (e) { output = `${e.stdout}${e.stderr}`; }
      expect(output, `tsc -p ${name}`).toBe('');
    }
    // and the file would not pass if a read-only member were writable: drop one @ts-expect-error
    fs.writeFileSync(path.join(app, 'consumer.ts'), consumerSource().replace('// @ts-expect-error read-only\ncl.maskFormat', 'cl.maskFormat'));
    let output = '';
    try { run(path.join(app, 'node_modules/.bin/tsc'), ['-p', 'tsconfig.bundler.json'], app); } catch (e) { output = `${e.stdout}`; }
    expect(output).toMatch(/consumer\.ts\(\d+,\d+\): error TS2540: Cannot assign to 'maskFormat' because it is a read-only property/);
  }, 120_000);

  describe('the README\'s import-map page, served from the scratch project', () => {
    /** @type {import('playwright-core').Browser} */ let browser;
    /** @type {{url: string, close: () => Promise<void>}} */ let server;
    beforeAll(async () => {
      const html = /```html\n([\s\S]*?)```/.exec(README);
      if (!html) throw new Error('README has no html block');
      fs.writeFileSync(path.join(app, 'index.html'), html[1]);
      fs.copyFileSync(path.join(ROOT, 'examples/minimal.js'), path.join(app, 'main.js')); // the README example (test/readme.browser.test.js)
      server = await serve(app);
      browser = await launchChromium();
    }, 60_000);
    afterAll(async () => { await browser?.close(); await server?.close(); });

    test('renders the lit plane, with no error', async () => {
      const page = await browser.newPage({ viewport: { width: 160, height: 120 } });
      const problems = watchProblems(page);
      await page.addInitScript(WATCH_GL);
      await page.goto(server.url);
      await page.waitForFunction(() => /** @type {any} */ (window).__gl, null, { timeout: 30_000 });
      await frames(page, 3);
      const seen = await lastFrame(page);
      const modules = await page.evaluate(() => performance.getEntriesByType('resource').map((e) => e.name.replace(location.origin, '')));
      expect(problems).toEqual([]);
      expect(seen.error).toBe(0);
      expect(seen.lit).toBeGreaterThan(0.1);
      expect(modules).toContain('/node_modules/webgl-clustered-lights/dist/webgl-clustered-lights.js');
      await page.close();
    }, 60_000);
  });
});

/** A TypeScript application using every documented export, member and type. */
function consumerSource() {
  const mainTypes = TYPES.filter((t) => t.entry === 'webgl-clustered-lights').map((t) => t.name);
  const refTypes = TYPES.filter((t) => t.entry.endsWith('/reference')).map((t) => t.name);
  return `// Every documented export, member and type of webgl-clustered-lights, as an application writes them.
import { ${MAIN.join(', ')} } from 'webgl-clustered-lights';
import type { ${mainTypes.join(', ')} } from 'webgl-clustered-lights';
import { ${REFERENCE.join(', ')} } from 'webgl-clustered-lights/reference';
import type { ${refTypes.join(', ')} } from 'webgl-clustered-lights/reference';
import * as twgl from 'twgl.js';
import { mat4 } from 'gl-matrix';

declare const canvas: HTMLCanvasElement;
const gl = canvas.getContext('webgl2') as WebGL2RenderingContext;
const options: ClusteredLightingOptions = {
  maxLights: 1000, tileSize: 16, slices: 32, sliceNear: null, maxLightsPerCluster: 64, maskFormat: 'auto', occupancy: true,
  checkErrors: false, gpuTimers: true, depthCulling: 'behind', lodPixels: 0, preserveState: 'bindings', culling: 'gpu', memoryBudgetMB: 512,
};
const defaults: Readonly<Required<ClusteredLightingOptions>> = DEFAULT_OPTIONS;
const cl: ClusteredLighting = createClusteredLighting(gl, options);
const lights: LightSpec[] = [
  { position: [0, 1, 0], range: 3 },
  { type: 'spot', position: new Float32Array(3), color: [1, 0.5, 0], intensity: 2, range: rangeForIntensity(2, 1 / 16),
    direction: [0, -1, 0], innerConeAngle: 0.1, outerConeAngle: 0.4 },
];
cl.setLights(lights);
cl.setLights(lights, 2);
cl.setLight(0, lights[0]);
const got: LightSpec | null = cl.getLight(0);
const count: number = cl.lightCount;
cl.lightCount = 1;
cl.setLightCount(2);
cl.setOrigin([0, 0, 0]);
const origin: readonly number[] = cl.origin;
cl.setCulling('cpu');
cl.setCulling('gpu');
const culling: 'gpu' | 'cpu' = cl.culling;
cl.setLodPixels(2);
const lod: number = cl.lodPixels;
cl.resize(640, 480);
const view = mat4.create(), projection = mat4.perspective(mat4.create(), 1, 4 / 3, 0.1, 100);
const camera: Camera = { view, projection, near: 0.1, far: 100 };
cl.update(camera);
const depth: DepthInput | null = cl.depthPrepass((g: WebGL2RenderingContext) => g.drawArrays(g.TRIANGLES, 0, 3), { reversed: false });
cl.update({ view, projection, depth });
cl.update({ view, projection, depth: { texture: gl.createTexture(), clearDepth: 1, zeroToOne: false } });
const programInfo = twgl.createProgramInfo(gl, ['', '']);
cl.setUniforms(programInfo);
const nextUnit: number = cl.bindUniforms(programInfo.program, 2);
const uniforms: ChunkUniforms = cl.uniforms;
twgl.setUniforms(programInfo, cl.uniforms);
const samplers: readonly string[] = cl.textureUniforms;
const chunk: string = cl.glsl;
const own: WebGLProgram = cl.createProgram('#version 300 es\\nvoid main() {}', '#include "clustered"', { name: 'mine' });
const forward: ForwardProgram = cl.createForwardProgram('vs', 'fs', { name: 'variants' });
const lean: WebGLProgram = forward.program;
const leanInfo: twgl.ProgramInfo = forward.programInfo;
const variant: { spots: boolean, overflow: boolean } = forward.variant;
const failed: unknown[] = forward.errors;
forward.dispose();
const features: ShaderFeatures = cl.features;
const needsSpots: boolean = features.spots && features.overflow;
const info: ClusteredLightingInfo = cl.info;
const bytes: number | undefined = info.memory?.total;
const budget: number = info.memoryBudgetMB;
const bound: number = info.limits.maxLightsPerCluster + info.limits.MAX_ARRAY_TEXTURE_LAYERS + info.limits.MAX_DRAW_BUFFERS + info.limits.MAX_TEXTURE_SIZE;
const skipped: number = info.gpuTimersSkipped + info.framesSkipped + info.liveObjects;
const format: MaskFormat = cl.maskFormat;
const times: GpuTimes | null = cl.gpuTimes;
const total: number | undefined = times?.total;
const gpuLights: GpuLights = { buffer: gl.createBuffer(), count: 10 };
cl.useGpuLights(gpuLights);
cl.useGpuLights({ texture: gl.createTexture(), count: 1 });
cl.useGpuLights(null);
const layout: Float32Array = packLights(lights, new Float32Array(2 * LIGHT_FLOATS), { start: 0, origin: [0, 0, 0] });
const sizes: number = LIGHT_TEXELS * LIGHTS_PER_ROW + MAX_LIGHTS + POINT_MARK;
const stop: () => void = cl.onRestored(() => { cl.useGpuLights(gpuLights); });
stop();
const lost: boolean = cl.contextLost;
const packed: Float32Array = cl.packedLights;
const capacity: number = cl.capacity + cl.maxLights;

async function debug(): Promise<number> {
  const lists: ClusterReadback = await cl.readClusters();
  const stats: ClusterStats = lists.stats;
  const grid: Grid = lists.grid;
  const bounds = await cl.readBounds();
  const depths = await cl.readDepthBounds();
  const g: Grid = makeGrid({ width: 640, height: 480, tileSize: 16, slices: 24, near: 0.1, far: 100, sliceNear: null, projection });
  const p: ProjectionParams = projectionParams(projection);
  const nf: { near: number, far: number } | null = nearFarFromProjection(projection);
  const s0: number = defaultSliceNear(0.1, 100) + sliceOfDepth(g, 5) + sliceDepthRange(g, 3)[0];
  const [tx, ty] = tileOfPixel(g, 10, 10);
  const c: number = clusterIndex(g, tx, ty, 2);
  const [cx, cy, cs] = clusterCoords(g, c);
  const slopes: number[] = tileSlopes(g, cx, cy);
  const px: number = pixelOfSlopeX(g, slopeOfPixelX(g, 3)) + pixelOfSlopeY(g, slopeOfPixelY(g, 4));
  const disk: [number, number] | null = axisSlopeBounds(0, 5, 1, 0.1);
  const vl: ViewLight[] = viewLights(view, cl.packedLights, 2);
  const b = lightBounds(g, vl[0]);
  const sphere: [number, number] = spotSphere(3, Math.cos(0.4), Math.sin(0.4));
  const tile: TileClusters = depths.tiles[0];
  const plain: TileClusters = tileClusters(g, 0.1, Infinity);
  const { f0, f1, d0, d1 } = clusterSlices(g, plainTile(g), cs);
  const fine: number = fineSliceOfDepth(g, 5) + fineSliceDepthRange(g, f0)[1] + REFINE * f1 + tile.n + plain.m;
  const meets: boolean = sphereMeetsCone(tileCone(g, 0, 0), vl[0]) && lightMeetsCluster(g, 0, 0, d0, d1, vl[0]);
  const ref: ReferenceLists = referenceCull(g, vl, depths.tiles);
  const cmp: ListComparison = compareLists(ref, { ...lists, capacity: cl.capacity });
  const surface: Surface64 = { position: [0, 0, 0], normal: [0, 1, 0], viewDir: [0, 0, 1], albedo: [1, 1, 1], roughness: 0.5, metallic: 0 };
  const rgb: number[] = shadeLight64(surface, checkLight(0, lights[0]));
  const all: number[] = shadeAll64(surface, lights.map((l, i) => checkLight(i, l)));
  return stats.overflowed + grid.clusterCount + bounds.length + p.p00 + (nf ? nf.near : 0) + s0 + px + slopes.length + (disk ? disk[0] : 0) +
    (b.visible ? b.tx0 : 0) + sphere[1] + (meets ? 1 : 0) + cmp.falseNegatives + d0 + d1 + fine + rgb[0] + all[0];
}
debug().catch((e: unknown) => {
  if (e instanceof ShaderError) console.log(e.pass, e.file, e.log, e.source);
  else if (e instanceof StateError || e instanceof CapabilityError) console.log(e.name, e.message);
});
cl.dispose();

// Read-only members refuse assignment.
// @ts-expect-error read-only
cl.maskFormat = 'rgba8';
// @ts-expect-error read-only
cl.capacity = 3;
// @ts-expect-error read-only
cl.maxLights = 3;
// @ts-expect-error read-only
cl.culling = 'cpu';
// @ts-expect-error read-only
cl.origin = [0, 0, 0];
// @ts-expect-error read-only
cl.lodPixels = 2;
// @ts-expect-error read-only
cl.packedLights = new Float32Array(12);
// @ts-expect-error read-only
cl.gpuTimes = null;
// @ts-expect-error read-only
cl.glsl = '';
// @ts-expect-error read-only
cl.textureUniforms = [];
// @ts-expect-error read-only
cl.contextLost = false;
// @ts-expect-error read-only
cl.features = { spots: false, overflow: false };
// @ts-expect-error read-only
cl.info = info;
// @ts-expect-error read-only
cl.uniforms = uniforms;
// @ts-expect-error DEFAULT_OPTIONS is frozen
DEFAULT_OPTIONS.maxLights = 5;
// @ts-expect-error an unknown option
createClusteredLighting(gl, { tileSz: 3 });
// @ts-expect-error a light needs a range
cl.setLight(0, { position: [0, 0, 0] });
// @ts-expect-error an unknown camera key
cl.update({ view, projection, fov: 1 });

export { got, count, origin, culling, lod, nextUnit, samplers, chunk, own, lean, leanInfo, variant, failed, needsSpots, bytes, budget, bound, skipped,
  format, total, layout, sizes, lost, packed, capacity, defaults };
`;
}
