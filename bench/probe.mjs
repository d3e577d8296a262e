#!/usr/bin/env node
// `npm run probe -- [--browser chromium|firefox] [--frames N] [--statements K]`: what a software
// renderer charges a fragment shader for, measured with one expensive shader in five settings.
// It backs docs/benchmark.md ("What SwiftShader charges for", its first item) on why the forward
// pass costs what it does in SwiftShader and llvmpipe:
//   shaded     the body runs for every fragment (the reference cost)
//   occluded   the same draw behind a cheap occluder (depth test LESS): every fragment fails the
//              depth test. A renderer with an early depth test skips the shader here; one without
//              it shades every fragment, then throws the result away
//   untaken    the body under a branch that no fragment takes (gl_FragCoord.x < 0)
//   half       the body under a branch that the left half of the screen takes
//   zero-trip  the body in a loop that no fragment enters (its trip count, 0, computed per fragment)
// Each is a full-screen triangle at 320x180 drawn in its own frame, ended by a 1-pixel readPixels
// (as the benchmark ends a frame), timed on the CPU's clock; the median of --frames frames, less
// the median of the same frame with the cheap shader (and, for `occluded`, the occluder's draw).
// The body is --statements lines of trigonometry on a vec3 (straight-line code, no loop), so its
// cost is its length. Read the ratios to `shaded`: 0 is "skipped", 1 is "run in full".
import { launch } from './browser.mjs';
import { quantile } from './record.mjs';

/** Browsers the probe runs in (bench/browser.mjs). */
const BROWSERS = ['chromium', 'firefox'];

/** @param {string[]} argv */
function parseArgs(argv) {
  const o = { browser: /** @type {'chromium' | 'firefox'} */ ('chromium'), frames: 15, statements: 60 };
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i], next = () => argv[++i];
    if (a === '--browser') o.browser = /** @type {any} */ (next());
    else if (a === '--frames') o.frames = Number(next());
    else if (a === '--statements') o.statements = Number(next());
    else throw new Error(`unknown argument ${a} (see the top of bench/probe.mjs)`);
  }
  if (!BROWSERS.includes(o.browser)) throw new Error(`--browser ${o.browser}: must be one of ${BROWSERS.join(', ')}`);
  for (const k of /** @type {const} */ (['frames', 'statements'])) {
    if (!Number.isInteger(o[k]) || o[k] < 1) throw new Error(`--${k} ${o[k]}: must be a whole number of at least 1`);
  }
  return o;
}

/**
 * The cost of each setting's timed draw alone, from the frames' medians: its frame less the frame
 * with the cheap draw in its place (for `occluded`, less the frame with the occluder alone).
 * @param {Record<string, number>} m medians by frame kind (measure's `frames`)
 */
function ownCosts(m) {
  return {
    shaded: m.shaded - m.cheap,
    occluded: m.occluded - m.occluder,
    untaken: m.untaken - m.cheap,
    half: m.half - m.cheap,
    zeroTrip: m.zeroTrip - m.cheap,
  };
}

/**
 * Runs in the page: the five settings, each timed over `frames` frames, interleaved.
 * @param {{frames: number, statements: number}} o
 */
function measure(o) {
  const canvas = document.createElement('canvas');
  canvas.width = 320; canvas.height = 180;
  document.body.appendChild(canvas);
  const gl = /** @type {WebGL2RenderingContext} */ (canvas.getContext('webgl2', { antialias: false, depth: true }));
  if (!gl) throw new Error('no WebGL2 context');
  const body = Array.from({ length: o.statements }, () => 'a = sin(a * 1.7 + vec3(0.1, 0.2, 0.3)) * cos(a.yzx);').join('\n');
  const wrap = {
    cheap: '',
    shaded: body,
    untaken: `if (gl_FragCoord.x < 0.0) {\n${body}\n}`,
    half: `if (gl_FragCoord.x < 160.0) {\n${body}\n}`,
    zeroTrip: `int trips = gl_FragCoord.x < 0.0 ? 1 : 0;\nfor (int i = 0; i < trips; i++) {\n${body}\n}`,
  };
  const vs = `#version 300 es
uniform float z;
void main() { gl_Position = vec4(vec2(gl_VertexID & 1, gl_VertexID >> 1) * 4.0 - 1.0, z, 1.0); }`;
  /** @param {string} code */
  const program = (code) => {
    const fs = `#version 300 es
precision highp float;
out vec4 color;
void main() {
  vec3 a = vec3(gl_FragCoord.xy * 0.01, 0.3);
${code}
  color = vec4(a, 1.0);
}`;
    const p = /** @type {WebGLProgram} */ (gl.createProgram());
    for (const [type, src] of /** @type {[number, string][]} */ ([[gl.VERTEX_SHADER, vs], [gl.FRAGMENT_SHADER, fs]])) {
      const s = /** @type {WebGLShader} */ (gl.createShader(type));
      gl.shaderSource(s, src); gl.compileShader(s);
      if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error(`shader: ${gl.getShaderInfoLog(s)}`);
      gl.attachShader(p, s);
    }
    gl.linkProgram(p);
    if (!gl.getProgramParameter(p, gl.LINK_STATUS)) throw new Error(`link: ${gl.getProgramInfoLog(p)}`);
    return p;
  };
  const programs = Object.fromEntries(Object.entries(wrap).map(([k, code]) => [k, program(code)]));
  /** @param {WebGLProgram} p @param {number} z */
  const draw = (p, z) => { gl.useProgram(p); gl.uniform1f(gl.getUniformLocation(p, 'z'), z); gl.drawArrays(gl.TRIANGLES, 0, 3); };
  const px = new Uint8Array(4);
  // Each setting: the draws of one frame (the occluder at depth 0.25 in window space, the timed draw at 0.75).
  /** @type {Record<string, () => void>} */
  const frames = {
    empty: () => {},
    cheap: () => draw(programs.cheap, 0.5),
    occluder: () => draw(programs.cheap, -0.5),
    shaded: () => draw(programs.shaded, 0.5),
    occluded: () => { draw(programs.cheap, -0.5); draw(programs.shaded, 0.5); },
    untaken: () => draw(programs.untaken, 0.5),
    half: () => draw(programs.half, 0.5),
    zeroTrip: () => draw(programs.zeroTrip, 0.5),
  };
  gl.viewport(0, 0, 320, 180);
  gl.enable(gl.DEPTH_TEST);
  gl.depthFunc(gl.LESS);
  /** @type {Record<string, number[]>} */ const ms = Object.fromEntries(Object.keys(frames).map((k) => [k, []]));
  const run = (/** @type {string} */ k) => {
    const t = performance.now();
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    frames[k]();
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
    return performance.now() - t;
  };
  const names = Object.keys(frames);
  for (const k of names) run(k); // warm-up: pipelines are compiled at first use
  // The occluder must hide the timed draw: the occluded frame's pixel is the cheap shader's.
  run('cheap'); const cheapPx = [...px];
  run('occluded');
  if (px.some((v, i) => v !== cheapPx[i])) throw new Error(`the occluder did not hide the draw: pixel ${[...px]} against ${cheapPx}`);
  run('shaded');
  if (px.every((v, i) => v === cheapPx[i])) throw new Error('the shaded draw left the cheap shader\'s pixel: the probe cannot tell them apart');
  for (let f = 0; f < o.frames; f++) for (let j = 0; j < names.length; j++) { const k = names[(j + f) % names.length]; ms[k].push(run(k)); }
  const error = gl.getError();
  if (error !== gl.NO_ERROR) throw new Error(`GL error 0x${error.toString(16)}`);
  const dbg = gl.getExtension('WEBGL_debug_renderer_info');
  return { ms, renderer: dbg ? gl.getParameter(dbg.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER) };
}

async function main() {
  const o = parseArgs(process.argv.slice(2));
  const browser = await launch(o.browser);
  try {
    const r = await browser.evaluateIn('<!doctype html><body style="margin:0"></body>', measure, { frames: o.frames, statements: o.statements });
    /** @type {Record<string, number>} */ const m = Object.fromEntries(Object.entries(r.ms).map(([k, a]) => [k, /** @type {number} */ (quantile(/** @type {number[]} */ (a), 0.5))]));
    const own = ownCosts(m);
    console.log(`probe: ${browser.name} ${browser.version}, ${r.renderer}`);
    console.log(`probe: 320x180, ${o.statements} statements, median of ${o.frames} frames; frame with no draw ${m.empty.toFixed(2)} ms, with the cheap shader ${m.cheap.toFixed(2)} ms`);
    for (const [k, v] of Object.entries(own)) console.log(`  ${k.padEnd(9)} ${v.toFixed(2).padStart(7)} ms  ${(v / own.shaded).toFixed(2)} of shaded`);
  } finally { await browser.close(); }
}

if (import.meta.url === `file://${process.argv[1]}`) main().catch((e) => { console.error(e); process.exit(1); });
export { ownCosts, parseArgs };
