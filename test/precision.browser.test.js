// Large worlds: points on a lit floor at world offsets up to 1e6, shaded on the GPU (float32)
// and in float64 on the CPU (src/reference/shading.js). Each sample is drawn as one point carrying
// its own position, so rasterizer snapping does not blur the comparison: what is left is the
// float32 error. Without the origin option positions are float32 world coordinates; with it
// (setOrigin + camera-relative positions) they are small. Prints both errors per offset and the
// largest offset that stays under 1/255.
import { expect, test } from 'vitest';
import * as twgl from 'twgl.js';
import { mat4, vec4 } from 'gl-matrix';
import { createClusteredLighting } from '../src/index.js';
import { checkLight, shadeAll64 } from '../src/reference/index.js';
import { mulberry32 } from '../scenes/random.js';
import { makeContext } from './helpers/gpu.js';

const W = 96, H = 64, N = 32, OFFSETS = [0, 1e2, 1e3, 1e4, 3e4, 1e5, 3e5, 1e6];

const VERT = `#version 300 es
in vec3 position;
out vec3 vPos;
void main() {
  vPos = position;
  int i = gl_VertexID;
  gl_Position = vec4((vec2(float(i % ${N}), float(i / ${N})) + 0.5) / float(${N}) * 2.0 - 1.0, 0.0, 1.0);
  gl_PointSize = 1.0;
}`;
const frag = (chunk) => `#version 300 es
precision highp float;
${chunk}
in vec3 vPos;
uniform vec3 uEye;
uniform int uMode;
out vec4 outColor;
void main() {
  ClSurface s = ClSurface(vPos, vec3(0.0, 1.0, 0.0), normalize(uEye - vPos), vec3(0.8), 0.6, 0.0);
  outColor = vec4(uMode == 1 ? clShadeAll(s) : clShade(s), 1.0);
}`;

function localLights() {
  const r = mulberry32(99);
  return Array.from({ length: 40 }, () => ({
    position: [30 * r() - 15, 0.3 + 1.5 * r(), 30 * r() - 15], color: [r(), r(), r()], intensity: 0.3 + 0.6 * r(), range: 3 + 3 * r(),
  }));
}

/** Max |GPU - float64| (display units: clamped to 0..1) and whether clustered == brute force. */
function measure(X, useOrigin) {
  const O = [X, 0, X];
  const { gl } = makeContext(N, N);
  gl.getExtension('EXT_color_buffer_float');
  const cl = createClusteredLighting(gl, { maxLights: 64, tileSize: 16, slices: 12, checkErrors: true });
  const world = localLights().map((l) => ({ ...l, position: l.position.map((v, k) => v + O[k]) }));
  cl.setLights(world);
  if (useOrigin) cl.setOrigin(O);
  cl.resize(W, H);
  const eye = [O[0] + 0.3, 2.2, O[2] + 9.1], target = [O[0] + 0.2, 0, O[2] + 0.1];
  const view = mat4.lookAt(new Float64Array(16), eye, target, [0, 1, 0]);
  const projection = mat4.perspective(new Float64Array(16), Math.PI / 3, W / H, 0.1, 100);
  cl.update({ view, projection, near: 0.1, far: 100 });
  // Sample points: floor hits of rays through an N x N grid of the view, in float64.
  const inv = mat4.invert(new Float64Array(16), mat4.multiply(new Float64Array(16), projection, view));
  const samples = [];
  for (let j = 0; j < N; j++) for (let i = 0; i < N; i++) {
    const far = vec4.transformMat4(new Float64Array(4), [((i + 0.5) / N) * 2 - 1, ((j + 0.5) / N) * 1.6 - 1, 1, 1], inv);
    const dir = [0, 1, 2].map((k) => far[k] / far[3] - eye[k]);
    const t = -eye[1] / dir[1];
    samples.push(dir[1] < 0 && t < 60 ? [eye[0] + t * dir[0], 0, eye[2] + t * dir[2]] : null);
  }
  const shift = useOrigin ? O : [0, 0, 0];
  const positions = samples.flatMap((p) => (p ? p.map((v, k) => v - shift[k]) : [NaN, NaN, NaN]));
  const prog = twgl.createProgramInfo(gl, [VERT, frag(cl.glsl)], { errorCallback: (m) => { throw new Error(m); } });
  const buf = twgl.createBufferInfoFromArrays(gl, { position: { numComponents: 3, data: new Float32Array(positions) } });
  const fbi = twgl.createFramebufferInfo(gl, [{ internalFormat: gl.RGBA32F, minMag: gl.NEAREST }], N, N);
  const images = [0, 1].map((mode) => {
    twgl.bindFramebufferInfo(gl, fbi);
    gl.clearBufferfv(gl.COLOR, 0, [0, 0, 0, 0]);
    gl.useProgram(prog.program);
    twgl.setBuffersAndAttributes(gl, prog, buf);
    cl.setUniforms(prog);
    twgl.setUniforms(prog, { uEye: eye.map((v, k) => v - shift[k]), uMode: mode });
    gl.drawArrays(gl.POINTS, 0, N * N);
    const px = new Float32Array(N * N * 4);
    gl.readPixels(0, 0, N, N, gl.RGBA, gl.FLOAT, px);
    return px;
  });
  twgl.bindFramebufferInfo(gl, null);
  expect(gl.getError()).toBe(gl.NO_ERROR);
  const lights = world.map((l, i) => checkLight(i, l));
  const disp = (v) => Math.min(1, Math.max(0, v));
  let maxErr = 0, lit = 0, clusteredEqualsBrute = true;
  samples.forEach((P, k) => {
    if (!P) return;
    const v = [0, 1, 2].map((c) => eye[c] - P[c]), vl = Math.hypot(...v);
    const want = shadeAll64({ position: P, normal: [0, 1, 0], viewDir: v.map((c) => c / vl), albedo: [0.8, 0.8, 0.8], roughness: 0.6, metallic: 0 }, lights);
    if (want[0] + want[1] + want[2] > 0.01) lit++;
    for (let c = 0; c < 3; c++) {
      maxErr = Math.max(maxErr, Math.abs(disp(images[0][4 * k + c]) - disp(want[c])));
      if (images[0][4 * k + c] !== images[1][4 * k + c]) clusteredEqualsBrute = false;
    }
  });
  expect(lit).toBeGreaterThan(100);
  cl.dispose();
  return { maxErr, clusteredEqualsBrute };
}

test('shading error against float64 at world offsets up to 1e6, with and without the origin option', () => {
  const rows = OFFSETS.map((X) => ({ X, without: measure(X, false), with: measure(X, true) }));
  const limit = rows.filter((r) => r.without.maxErr < 1 / 255).map((r) => r.X).pop();
  console.log('offset      max error without origin   with origin   (display units; 1/255 = 3.9e-3)');
  for (const r of rows) console.log(`${String(r.X).padEnd(10)}  ${r.without.maxErr.toExponential(2).padEnd(25)}  ${r.with.maxErr.toExponential(2)}`);
  console.log(`largest offset under 1/255 without the origin option: ${limit}`);
  for (const r of rows) {
    expect(r.with.maxErr).toBeLessThan(1 / 255); // the option keeps every offset accurate
    expect(r.with.clusteredEqualsBrute).toBe(true); // and the lists complete
    expect(r.without.clusteredEqualsBrute).toBe(true);
  }
  const at1e6 = rows[rows.length - 1];
  expect(at1e6.without.maxErr).toBeGreaterThan(1 / 255);
});
