// A small forward renderer over twgl.js that shades a mesh with the clustered lighting chunk:
// the same code serves the tests, the playground and the benchmark. `mode` 0 = clustered
// (clShade), 1 = brute force (clShadeAll); one program, so both paths compile the same way.

import * as twgl from 'twgl.js';

/** The vertex shader of the scene renderer (position + normal, world space). */
export const SCENE_VERT = `#version 300 es
in vec3 position;
in vec3 normal;
uniform mat4 uViewProj;
out vec3 vPos;
out vec3 vNormal;
void main() {
  vPos = position;
  vNormal = normal;
  gl_Position = uViewProj * vec4(position, 1.0);
}
`;

/** @param {string} chunk */
export function forwardFragment(chunk) {
  return `#version 300 es
precision highp float;
${chunk}
in vec3 vPos;
in vec3 vNormal;
uniform vec3 uEye;
uniform vec3 uAlbedo;
uniform float uRoughness;
uniform float uMetallic;
uniform float uExposure;
uniform int uMode;
uniform float uAlpha;
out vec4 outColor;
void main() {
  ClSurface s = ClSurface(vPos, normalize(vNormal), normalize(uEye - vPos), uAlbedo, uRoughness, uMetallic);
  vec3 c = uMode == 1 ? clShadeAll(s) : clShade(s);
  outColor = vec4(c * uExposure, uAlpha);
}
`;
}

/**
 * @param {WebGL2RenderingContext} gl
 * @param {{glsl: string, setUniforms: (p: twgl.ProgramInfo) => void}} cl clustered lighting (its chunk and uniforms)
 * @param {import('./geometry.js').MeshArrays} mesh
 */
export function createSceneRenderer(gl, cl, mesh) {
  const programInfo = twgl.createProgramInfo(gl, [SCENE_VERT, forwardFragment(cl.glsl)], {
    errorCallback: (msg) => { throw new Error(`scene shader: ${msg}`); },
  });
  const bufferInfo = twgl.createBufferInfoFromArrays(gl, { position: mesh.position, normal: mesh.normal });
  const vao = twgl.createVertexArrayInfo(gl, programInfo, bufferInfo);
  return {
    programInfo,
    vertexArrayInfo: vao,
    /**
     * @param {{viewProj: ArrayLike<number>, eye: ArrayLike<number>, mode?: number, albedo?: number[], roughness?: number,
     *          metallic?: number, exposure?: number, alpha?: number, clear?: boolean}} f
     */
    draw(f) {
      gl.useProgram(programInfo.program);
      twgl.setBuffersAndAttributes(gl, programInfo, vao);
      cl.setUniforms(programInfo);
      twgl.setUniforms(programInfo, {
        uViewProj: f.viewProj, uEye: f.eye, uMode: f.mode ?? 0, uAlbedo: f.albedo ?? [0.8, 0.8, 0.8],
        uRoughness: f.roughness ?? 0.6, uMetallic: f.metallic ?? 0, uExposure: f.exposure ?? 1, uAlpha: f.alpha ?? 1,
      });
      twgl.drawBufferInfo(gl, vao);
      gl.bindVertexArray(null);
    },
    dispose() {
      gl.deleteProgram(programInfo.program);
      for (const a of Object.values(bufferInfo.attribs || {})) gl.deleteBuffer(a.buffer);
      gl.deleteVertexArray(vao.vertexArrayObject);
    },
  };
}
