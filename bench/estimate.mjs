// A rough cost model of one case in seconds (SwiftShader on 2 shared cores, fitted to runs
// here), only for the progress line's "time left" and for per-case timeouts. The runner rescales
// it by how long the finished cases really took, so it needs to be right in proportion only.

/**
 * Seconds of one frame.
 * @param {any} c a planned case
 */
export function frameSeconds(c) {
  const px = (c.width * c.height) / 57600, n = c.lights, indoor = c.scene === 'indoor';
  const wide = c.eps ? Math.max(1, 1 / 16 / c.eps) ** 1.2 : 1; // longer ranges: more lights per fragment
  switch (c.method) {
    case 'reference': return 2.8e-3 * n * px * (indoor ? 2.5 : 1);
    case 'brute-force': return 3.4e-3 * n * px * (indoor ? 1.6 : 1);
    case 'three': return n >= 1024 ? 0 : 5e-3 * n * px;
    case 'babylon': return 0.03 + 1.25e-4 * n * (0.3 + 0.7 * px);
    case 'playcanvas': return 0.02 + 0.8e-4 * Math.min(n, 8191) * (0.3 + 0.7 * px);
    default: return (0.03 + 8e-5 * n * (0.3 + 0.7 * px) * wide) * (indoor ? 3 : 1);
  }
}

/**
 * Seconds of a whole case (page load, set-up, frames of the protocol, measurement passes).
 * @param {any} c @param {{warmup: number, frames: number, minFrames: number, budgetMs: number}} p @param {boolean} measure
 */
export function caseSeconds(c, p, measure) {
  if (c.skip) return 0;
  const f = frameSeconds(c), b = p.budgetMs / 1000;
  if (c.method === 'reference') return 3 + f;
  const compile = c.method === 'three' ? (c.lights >= 1024 ? 8 : 0.1 * c.lights) : 1.5;
  const frames = 1 + Math.min(p.warmup - 1, Math.ceil(b / 3 / f)) + Math.max(p.minFrames, Math.min(p.frames, Math.ceil(b / f)));
  return 3 + compile + frames * f + (measure ? (c.page === 'ours' ? 2.5 * f : f) : 0);
}

/** @param {number} s */
export function clock(s) {
  if (!Number.isFinite(s)) return '?';
  s = Math.max(0, Math.round(s));
  const h = Math.floor(s / 3600), m = Math.floor((s % 3600) / 60), r = s % 60;
  return h ? `${h}h${String(m).padStart(2, '0')}m` : `${m}:${String(r).padStart(2, '0')}`;
}
