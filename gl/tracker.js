// Every GL object the module creates goes through a Tracker, so that dispose() can delete
// exactly those objects (and tests can count them), and context restore can rebuild them.

/**
 * @typedef {object} Tracker
 * @property {() => WebGLTexture} texture
 * @property {() => WebGLBuffer} buffer
 * @property {() => WebGLFramebuffer} framebuffer
 * @property {() => WebGLVertexArrayObject} vertexArray
 * @property {() => WebGLTransformFeedback} transformFeedback
 * @property {() => WebGLProgram} program
 * @property {(type: number) => WebGLShader} shader
 * @property {() => WebGLQuery} query
 * @property {(o: WebGLShader) => void} deleteShader
 * @property {(o: WebGLProgram) => void} deleteProgram
 * @property {(o: object | null | undefined) => void} release delete one tracked object now
 * @property {() => number} live number of live objects
 * @property {() => void} disposeAll delete everything still live (idempotent)
 * @property {() => void} forget drop every handle without deleting (the context was lost)
 * @property {(o: unknown) => boolean} released was this object deleted by us? (restoreState must not rebind it)
 * @property {(o: unknown) => boolean} owns is this object one of ours and live (not released, not forgotten with a lost
 *   context)? Answered here, where gl.isTexture() and its kin are synchronous round trips to the GPU process in Chromium
 */

/**
 * @param {WebGL2RenderingContext} gl
 * @returns {Tracker}
 */
export function createTracker(gl) {
  /** @type {Map<object, string>} */ const live = new Map();
  const dead = new WeakSet();
  /** @type {Record<string, (o: any) => void>} */
  const del = {
    texture: (o) => gl.deleteTexture(o), buffer: (o) => gl.deleteBuffer(o),
    framebuffer: (o) => gl.deleteFramebuffer(o), vertexArray: (o) => gl.deleteVertexArray(o),
    transformFeedback: (o) => gl.deleteTransformFeedback(o), program: (o) => gl.deleteProgram(o),
    shader: (o) => gl.deleteShader(o), query: (o) => gl.deleteQuery(o),
  };
  /** @template T @param {string} kind @param {T | null} o @returns {T} */
  const add = (kind, o) => {
    // createX returns null only with a lost context; a null handle is harmless to use there.
    if (o) live.set(/** @type {object} */ (o), kind);
    return /** @type {T} */ (o);
  };
  /** @param {object | null | undefined} o */
  const release = (o) => {
    if (!o || !live.has(o)) return;
    del[/** @type {string} */ (live.get(o))](o);
    live.delete(o);
    dead.add(o);
  };
  return {
    texture: () => add('texture', gl.createTexture()),
    buffer: () => add('buffer', gl.createBuffer()),
    framebuffer: () => add('framebuffer', gl.createFramebuffer()),
    vertexArray: () => add('vertexArray', gl.createVertexArray()),
    transformFeedback: () => add('transformFeedback', gl.createTransformFeedback()),
    program: () => add('program', gl.createProgram()),
    shader: (type) => add('shader', gl.createShader(type)),
    query: () => add('query', gl.createQuery()),
    deleteShader: release,
    deleteProgram: release,
    release,
    live: () => live.size,
    disposeAll: () => { for (const o of [...live.keys()]) release(o); },
    forget: () => live.clear(),
    released: (o) => !!o && typeof o === 'object' && dead.has(/** @type {object} */ (o)),
    owns: (o) => !!o && typeof o === 'object' && live.has(/** @type {object} */ (o)),
  };
}
