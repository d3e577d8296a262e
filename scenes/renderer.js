// A small forward renderer over twgl.js that shades a mesh with the clustered lighting chunk:
// the same code serves the tests and the benchmark (the playground has its own renderer,
// playground/render.js). `mode` 0 = clustered (clShade), 1 = brute force (clShadeAll); by
// default one program holds both, so that the tests compare two paths compiled the same way. A
// program that times one path holds that path alone (`shade`): in the software renderers every
// branch's code runs under a lane mask, taken or not, so the brute-force loop beside clShade cost
// the clustered path 1.2-1.3 ms of a 14-15 ms forward pass (Chromium, 256 plaza lights, 320x180),
// which no application's program pays.

import * as twgl from 'twgl.js';

/**
 * The vertex shader of the scene renderer (position + normal, world space). Invariant, so that
 * another program with it (the benchmark's probes after a depth pre-pass) passes an EQUAL depth test.
 */
export const SCENE_VERT = `#version 300 es
in vec3 position;
in vec3 normal;
uniform mat4 uViewProj;
out vec3 vPos;
out vec3 vNormal;
invariant gl_Position;
void main() {
  vPos = position;
  vNormal = normal;
  gl_Position = uViewProj * vec4(position, 1.0);
}
`;

/** The surface a scene fragment shader shades: interpolated position and normal, eye, material. */
export const SURFACE_INPUTS = `in vec3 vPos;
in vec3 vNormal;
uniform vec3 uEye;
uniform vec3 uAlbedo;
uniform float uRoughness;
uniform float uMetallic;
#define SCENE_SURFACE ClSurface(vPos, normalize(vNormal), normalize(uEye - vPos), uAlbedo, uRoughness, uMetallic)`;

/**
 * @typedef {'both' | 'clustered' | 'all'} ShadePaths which paths the forward program holds: both
 *   (uMode picks), clShade alone, or clShadeAll alone
 */
const SHADE_CALL = { both: 'uMode == 1 ? clShadeAll(s) : clShade(s)', clustered: 'clShade(s)', all: 'clShadeAll(s)' };

/** @param {string} chunk @param {ShadePaths} [shade] */
export function forwardFragment(chunk, shade = 'both') {
  const call = Object.hasOwn(SHADE_CALL, shade) ? SHADE_CALL[shade] : null;
  if (!call) throw new RangeError(`forwardFragment: shade=${JSON.stringify(shade)}, must be one of ${Object.keys(SHADE_CALL).join(', ')}`);
  return `#version 300 es
precision highp float;
${chunk}
${SURFACE_INPUTS}
uniform float uExposure;
${shade === 'both' ? 'uniform int uMode;\n' : ''}uniform float uAlpha;
out vec4 outColor;
void main() {
  ClSurface s = SCENE_SURFACE;
  vec3 c = ${call};
  outColor = vec4(c * uExposure, uAlpha);
}
`;
}

// invariant, as in SCENE_VERT: a depth pass of this program and the shading pass of that one give
// the same depths, so the shading pass can test against the depth pass with LEQUAL.
const DEPTH_VERT = `#version 300 es
in vec3 position;
uniform mat4 uViewProj;
invariant gl_Position;
void main() { gl_Position = uViewProj * vec4(position, 1.0); }
`;
/** A fragment shader that writes nothing useful: for depth-only draws. */
export const DEPTH_FRAG = `#version 300 es
precision highp float;
out vec4 o;
void main() { o = vec4(0.0); }
`;

/**
 * @param {WebGL2RenderingContext} gl
 * @param {{glsl: string, setUniforms: (p: twgl.ProgramInfo) => void, createForwardProgram?: (vs: string, fs: string, o?: {name?: string}) => any}} cl
 *   clustered lighting (its chunk and uniforms)
 * @param {import('./geometry.js').MeshArrays} mesh
 * @param {{variants?: boolean, shade?: ShadePaths}} [opt] variants: draw with cl.createForwardProgram (the
 *   leanest build for the last update(): no spot code without spots, no mask walk when nothing can
 *   overflow) instead of one program with every feature compiled in; shade: the paths the program
 *   holds (default both, `mode` picks; with one, `mode` is ignored)
 */
export function createSceneRenderer(gl, cl, mesh, opt = {}) {
  const onError = (/** @type {string} */ msg) => { throw new Error(`scene shader: ${msg}`); };
  const forward = opt.variants && cl.createForwardProgram ? cl.createForwardProgram(SCENE_VERT, forwardFragment('#include "clustered"', opt.shade), { name: 'scene' }) : null;
  const fixed = forward ? null : twgl.createProgramInfo(gl, [SCENE_VERT, forwardFragment(cl.glsl, opt.shade)], { errorCallback: onError });
  const programInfo = () => /** @type {twgl.ProgramInfo} */ (forward ? forward.programInfo : fixed);
  const bufferInfo = twgl.createBufferInfoFromArrays(gl, { position: mesh.position, normal: mesh.normal });
  // One vertex array per program: attribute locations are the linker's choice, per program.
  /** @type {Map<WebGLProgram, twgl.VertexArrayInfo>} */ const vaos = new Map();
  const vaoFor = (/** @type {twgl.ProgramInfo} */ p) => {
    let v = vaos.get(p.program);
    if (!v) vaos.set(p.program, v = twgl.createVertexArrayInfo(gl, p, bufferInfo));
    return v;
  };
  const vao = vaoFor(programInfo());
  /** @type {twgl.ProgramInfo | null} */ let depth = null;
  return {
    /** The program the next draw uses. */
    get programInfo() { return programInfo(); },
    /** Which features that program compiles in ({spots, overflow}), or null for the one fixed program. */
    get variant() { return forward ? forward.variant : null; },
    /** Variants that failed to build (the general one serves instead); always [] for the fixed program. */
    get errors() { return forward ? forward.errors : []; },
    vertexArrayInfo: vao,
    /**
     * @param {{viewProj: ArrayLike<number>, eye: ArrayLike<number>, mode?: number, albedo?: number[], roughness?: number,
     *          metallic?: number, exposure?: number, alpha?: number, clear?: boolean}} f
     */
    draw(f) {
      const p = programInfo(), v = vaoFor(p);
      gl.useProgram(p.program);
      twgl.setBuffersAndAttributes(gl, p, v);
      cl.setUniforms(p);
      twgl.setUniforms(p, {
        uViewProj: f.viewProj, uEye: f.eye, uMode: f.mode ?? 0, uAlbedo: f.albedo ?? [0.8, 0.8, 0.8],
        uRoughness: f.roughness ?? 0.6, uMetallic: f.metallic ?? 0, uExposure: f.exposure ?? 1, uAlpha: f.alpha ?? 1,
      });
      twgl.drawBufferInfo(gl, v);
      gl.bindVertexArray(null);
    },
    /**
     * A depth-only draw of the mesh, for cl.depthPrepass: `cl.depthPrepass(r.drawDepth(viewProj))`.
     * @param {ArrayLike<number>} viewProj
     */
    drawDepth(viewProj) {
      return (/** @type {WebGL2RenderingContext} */ g) => {
        depth ||= twgl.createProgramInfo(g, [DEPTH_VERT, DEPTH_FRAG], { errorCallback: onError });
        const v = vaoFor(depth);
        g.useProgram(depth.program);
        twgl.setBuffersAndAttributes(g, depth, v);
        twgl.setUniforms(depth, { uViewProj: viewProj });
        twgl.drawBufferInfo(g, v);
        g.bindVertexArray(null);
      };
    },
    dispose() {
      if (fixed) gl.deleteProgram(fixed.program);
      forward?.dispose();
      if (depth) gl.deleteProgram(depth.program);
      for (const a of Object.values(bufferInfo.attribs || {})) gl.deleteBuffer(a.buffer);
      for (const v of vaos.values()) gl.deleteVertexArray(v.vertexArrayObject || null);
      vaos.clear();
    },
  };
}
