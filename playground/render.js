// The playground's forward renderer over twgl.js: scene parts (opaque first, then transparent
// parts sorted back to front and blended), light markers, and the debug views. Every program
// that shades includes the library's chunk (cl.glsl) and the same display transform, so all
// modes and views go through the same code.

import * as twgl from 'twgl.js';
import { LIGHT_TEXELS, LIGHTS_PER_ROW } from 'webgl-clustered-lights';
import { DEPTH_FRAG } from '../scenes/renderer.js';
import { HEAT_GLSL } from './legend.js';
import DEBUG_FS from './glsl/debug.frag?raw';
import FORWARD_FS from './glsl/forward.frag?raw';
import MARKERS_FS from './glsl/markers.frag?raw';
import MARKERS_VS from './glsl/markers.vert?raw';
import OUTPUT from './glsl/output.glsl?raw';
import SCENE_VS from './glsl/scene.vert?raw';

export const VIEW_IDS = { heat: 1, slices: 2, overflow: 3, reach: 4 };
const REACH_IDS = { ratio: 0, evaluated: 1, reach: 2 };

/**
 * Compile and link with twgl; a failure throws an Error naming the program, the file and the
 * driver's log (shown on the page in plain words).
 * @param {WebGL2RenderingContext} gl @param {string} name @param {string[]} sources @param {object} [extra]
 */
export function program(gl, name, sources, extra = {}) {
  return twgl.createProgramInfo(gl, sources, {
    ...extra,
    errorCallback: (msg) => { throw Object.assign(new Error(`the shader "${name}" failed to compile or link:\n${msg}`), { shader: name }); },
  });
}

/** @param {string} chunk @param {string} body */
const fragment = (chunk, body) => `#version 300 es\nprecision highp float;\nprecision highp int;\n${chunk}\n${OUTPUT}\n${body}`;

/** @param {WebGL2RenderingContext} gl */
export function createRenderer(gl) {
  /** @type {{vao: WebGLVertexArrayObject, buffers: WebGLBuffer[], count: number, part: import('./scenes/index.js').Part}[]} */
  let parts = [];
  /** @type {{chunk: string, forward: twgl.ProgramInfo, debug: twgl.ProgramInfo} | null} */
  let programs = null;
  const define = `#define PL_LIGHTS_PER_ROW ${LIGHTS_PER_ROW}\n#define PL_LIGHT_TEXELS ${LIGHT_TEXELS}\n`;
  const markers = program(gl, 'markers (playground/glsl/markers.vert)', [MARKERS_VS.replace('precision highp float;', `precision highp float;\n${define}`), MARKERS_FS]);
  // The depth pre-pass (cl.depthPrepass): the opaque parts only, through the same vertex shader
  // as the shading, so that the depth is that of the surfaces the forward pass draws.
  const depthOnly = program(gl, 'depth pre-pass (playground/glsl/scene.vert)', [SCENE_VS, DEPTH_FRAG]);

  /** @param {twgl.ProgramInfo} pi @param {Record<string, any>} u @param {boolean} transparent @param {number[]} eye */
  function drawParts(pi, u, transparent, eye) {
    let list = parts.filter((p) => ((p.part.alpha ?? 1) < 1) === transparent);
    if (!list.length) return;
    if (transparent) {
      /** @param {number[]} c */
      const d = (c) => Math.hypot(c[0] - eye[0], c[1] - eye[1], c[2] - eye[2]);
      list = list.slice().sort((a, b) => d(b.part.centre || [0, 0, 0]) - d(a.part.centre || [0, 0, 0]));
      gl.enable(gl.BLEND);
      gl.blendFuncSeparate(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA, gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
      gl.depthMask(false);
    }
    gl.useProgram(pi.program);
    twgl.setUniforms(pi, u);
    for (const p of list) {
      twgl.setUniforms(pi, { uAlbedo: p.part.albedo, uRoughness: p.part.roughness, uMetallic: p.part.metallic, uAlpha: p.part.alpha ?? 1 });
      gl.bindVertexArray(p.vao);
      gl.drawArrays(gl.TRIANGLES, 0, p.count);
    }
    gl.bindVertexArray(null);
    gl.disable(gl.BLEND);
    gl.depthMask(true);
  }

  return {
    /** @param {import('./scenes/index.js').Part[]} sceneParts */
    setScene(sceneParts) {
      for (const p of parts) { gl.deleteVertexArray(p.vao); p.buffers.forEach((b) => gl.deleteBuffer(b)); }
      parts = sceneParts.map((part) => {
        const vao = /** @type {WebGLVertexArrayObject} */ (gl.createVertexArray());
        gl.bindVertexArray(vao);
        const buffers = [part.mesh.position, part.mesh.normal].map((data, loc) => {
          const b = /** @type {WebGLBuffer} */ (gl.createBuffer());
          gl.bindBuffer(gl.ARRAY_BUFFER, b);
          gl.bufferData(gl.ARRAY_BUFFER, new Float32Array(data), gl.STATIC_DRAW);
          gl.enableVertexAttribArray(loc);
          gl.vertexAttribPointer(loc, 3, gl.FLOAT, false, 0, 0);
          return b;
        });
        gl.bindVertexArray(null);
        gl.bindBuffer(gl.ARRAY_BUFFER, null);
        return { vao, buffers, count: part.mesh.position.length / 3, part };
      });
    },

    /** Programs for this chunk (recompiled only when the chunk's configuration changes). @param {string} chunk */
    setChunk(chunk) {
      if (programs && programs.chunk === chunk) return;
      const forward = program(gl, 'forward (playground/glsl/forward.frag)', [SCENE_VS, fragment(chunk, FORWARD_FS)]);
      const debug = program(gl, 'debug views (playground/glsl/debug.frag)', [SCENE_VS, fragment(chunk, DEBUG_FS.replace('//HEAT', HEAT_GLSL))]);
      if (programs) { gl.deleteProgram(programs.forward.program); gl.deleteProgram(programs.debug.program); }
      programs = { chunk, forward, debug };
    },

    /**
     * A depth-only draw of the opaque parts, for `cl.depthPrepass(renderer.drawDepth(viewProj))`:
     * glass is left out, so its fragments in front of the opaque depth walk the masks (exact).
     * @param {ArrayLike<number>} viewProj
     */
    drawDepth(viewProj) {
      return () => {
        gl.useProgram(depthOnly.program);
        twgl.setUniforms(depthOnly, { uViewProj: viewProj });
        for (const p of parts) {
          if ((p.part.alpha ?? 1) < 1) continue;
          gl.bindVertexArray(p.vao);
          gl.drawArrays(gl.TRIANGLES, 0, p.count);
        }
        gl.bindVertexArray(null);
      };
    },

    /**
     * Draw the scene into the bound framebuffer (already cleared).
     * @param {{viewProj: ArrayLike<number>, eye: number[], exposure: number, cl: any, view: string, mode: string,
     *          reach: string, heatMax: number, markers: boolean, lightCount: number, pixelScale: number}} f
     */
    draw(f) {
      const P = /** @type {NonNullable<typeof programs>} */ (programs);
      const lit = f.view === 'lit';
      const pi = lit ? P.forward : P.debug;
      const u = {
        ...f.cl.uniforms, uViewProj: f.viewProj, uEye: f.eye, uExposure: f.exposure, uMode: f.mode === 'brute' ? 1 : 0,
        uView: /** @type {any} */ (VIEW_IDS)[f.view] || 0, uReachShow: /** @type {any} */ (REACH_IDS)[f.reach] || 0, uHeatMax: f.heatMax,
      };
      gl.enable(gl.DEPTH_TEST);
      gl.depthFunc(gl.LESS);
      drawParts(pi, u, false, f.eye);
      if (lit && f.markers && f.lightCount) {
        gl.useProgram(markers.program);
        twgl.setUniforms(markers, { clLights: f.cl.uniforms.clLights, uViewProj: f.viewProj, uPixelScale: f.pixelScale, uSize: 0.15 });
        gl.enable(gl.BLEND);
        gl.blendFunc(gl.ONE, gl.ONE);
        gl.depthMask(false);
        gl.drawArrays(gl.POINTS, 0, f.lightCount);
        gl.depthMask(true);
        gl.disable(gl.BLEND);
      }
      drawParts(pi, u, true, f.eye);
      gl.disable(gl.DEPTH_TEST);
    },

    dispose() {
      this.setScene([]);
      if (programs) { gl.deleteProgram(programs.forward.program); gl.deleteProgram(programs.debug.program); }
      gl.deleteProgram(markers.program);
      gl.deleteProgram(depthOnly.program);
      programs = null;
    },
  };
}
