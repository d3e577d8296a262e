// `npm run profile -- --calls`: the wall time of every WebGL2 call during the timed frames, per
// context. Pass timers see only the GPU's side; a call that waits for the GPU process (a
// synchronous query: getParameter of state the browser does not cache, isTexture, getError,
// getBufferSubData) stalls the main thread and leaves the GPU idle, which only this shows. The
// wrapper costs a performance.now() pair a call: frame times with it on are not quoted.

/** @type {WeakMap<object, Map<string, [number, number]>>} */ const stats = new WeakMap();
let on = false, installed = false;
/** @type {Map<number, string> | null} */ let enumNames = null;

/** @param {unknown} v */
function enumName(v) {
  if (!enumNames) {
    enumNames = new Map();
    for (const k of Object.keys(WebGL2RenderingContext)) {
      const n = /** @type {any} */ (WebGL2RenderingContext)[k];
      if (typeof n === 'number' && !enumNames.has(n)) enumNames.set(n, k);
    }
  }
  return typeof v === 'number' ? enumNames.get(v) ?? `0x${v.toString(16)}` : String(v);
}

/** Wrap every method of WebGL2RenderingContext.prototype (once per page; counts only while timing). */
export function installCallTimer() {
  if (installed) return;
  installed = true;
  const P = /** @type {any} */ (WebGL2RenderingContext.prototype);
  for (const k of Object.getOwnPropertyNames(P)) {
    const d = Object.getOwnPropertyDescriptor(P, k);
    if (!d || typeof d.value !== 'function' || k === 'constructor') continue;
    const f = d.value;
    P[k] = function (/** @type {any[]} */ ...a) {
      if (!on) return f.apply(this, a);
      const t = performance.now();
      try { return f.apply(this, a); } finally {
        const dt = performance.now() - t;
        let s = stats.get(this);
        if (!s) stats.set(this, (s = new Map()));
        const key = k === 'getParameter' ? `getParameter(${enumName(a[0])})` : k;
        const c = s.get(key) || [0, 0];
        c[0]++; c[1] += dt;
        s.set(key, c);
      }
    };
  }
}

/** @param {boolean} v count from now (true) or stop (false) */
export function timeCalls(v) { on = v; }

/** What a context's calls cost while counting: {name: [calls, ms]}, or null. @param {object | undefined} gl */
export function callsOf(gl) {
  const s = gl && stats.get(gl);
  return s ? Object.fromEntries(s) : null;
}
