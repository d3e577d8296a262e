// Named errors. Every message says what was wrong (the bad value) and what is allowed,
// so that an application author can fix a call without reading our source.

/** A GLSL compile or link failure: names the pass and file, and shows the numbered source. */
export class ShaderError extends Error {
  /**
   * @param {string} message
   * @param {{pass: string, file: string, log: string, source: string}} info
   */
  constructor(message, info) {
    super(message);
    this.name = 'ShaderError';
    /** pass that owns the program */
    this.pass = info.pass;
    /** GLSL file (after #include resolution the file a failing line came from) */
    this.file = info.file;
    /** raw driver info log */
    this.log = info.log;
    /** numbered source with the failing lines marked */
    this.source = info.source;
  }
}

/** The device cannot do what was asked (missing extension, a limit too small, a failed self-test). */
export class CapabilityError extends Error {
  /** @param {string} message */
  constructor(message) {
    super(message);
    this.name = 'CapabilityError';
  }
}

/** The object was used after dispose(), or while its WebGL context is lost. */
export class StateError extends Error {
  /** @param {string} message */
  constructor(message) {
    super(message);
    this.name = 'StateError';
  }
}
