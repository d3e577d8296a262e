// The stats panel: FPS, CPU milliseconds per frame (and how much of it is per-light work), the
// library's per-pass GPU times (cl.gpuTimes) plus our own shading pass, cluster statistics from
// cl.readClusters() (asynchronous, at most twice a second, never awaited by the frame), and the
// GPU memory of every structure (cl.info.memory).

import { MAX_OUTLINED } from './overlays.js';

/** GPU time of the shading pass with EXT_disjoint_timer_query_webgl2, polled frames later. @param {WebGL2RenderingContext} gl */
export function createShadeTimer(gl) {
  const ext = gl.getExtension('EXT_disjoint_timer_query_webgl2');
  /** @type {WebGLQuery[]} */ const pending = [];
  /** @type {WebGLQuery | null} */ let active = null;
  /** @type {number | null} */ let latest = null;
  return {
    get available() { return !!ext; },
    get latest() { return latest; },
    begin() {
      if (!ext || pending.length >= 4) return;
      active = /** @type {WebGLQuery} */ (gl.createQuery());
      gl.beginQuery(ext.TIME_ELAPSED_EXT, active);
    },
    end() {
      if (!ext) return;
      if (active) { gl.endQuery(ext.TIME_ELAPSED_EXT); pending.push(active); active = null; }
      // Availability is known without a round trip; GPU_DISJOINT_EXT is a synchronous query in
      // Chromium, so it is read only when a result has arrived.
      if (!pending.length || !gl.getQueryParameter(pending[0], gl.QUERY_RESULT_AVAILABLE)) return;
      const q = /** @type {WebGLQuery} */ (pending.shift());
      if (!gl.getParameter(ext.GPU_DISJOINT_EXT)) latest = gl.getQueryParameter(q, gl.QUERY_RESULT) / 1e6;
      gl.deleteQuery(q);
    },
    dispose() { pending.forEach((q) => gl.deleteQuery(q)); pending.length = 0; },
  };
}

/** @param {number} b */
function bytes(b) {
  return b >= 1048576 ? `${(b / 1048576).toFixed(1)} MB` : `${(b / 1024).toFixed(b >= 10240 ? 0 : 1)} KB`;
}
/** @param {number} x @param {number} [d] */
const ms = (x, d = 1) => (x == null ? '–' : x.toFixed(d));
const nf = new Intl.NumberFormat('en-US');

/**
 * @param {HTMLElement} el
 * @param {() => any} getApp returns the app (its cl may change after a rebuild)
 */
export function createStats(el, getApp) {
  let frames = 0, since = performance.now(), fps = 0;
  /** Recent CPU times (ms per frame, and of it the per-light work): medians of the last 30 frames. @type {number[][]} */
  const recent = [];
  /** @param {number} k */
  const median = (k) => { const v = recent.map((r) => r[k]).sort((a, b) => a - b); return v.length ? v[v.length >> 1] : 0; };
  /** @type {any} */ let clusters = null;
  /** @type {any} */ let clusterOwner = null;
  let lastRead = 0, inFlight = false, lastFrame = 0, frameGap = 0;

  /** Start a readback if none is in flight and the last is older than `every` ms. @param {number} every */
  function readClusters(every) {
    const app = getApp(), cl = app.cl;
    if (inFlight || performance.now() - lastRead < every) return null;
    inFlight = true; lastRead = performance.now();
    return cl.readClusters().then((/** @type {any} */ r) => {
      if (app.cl === cl) { clusters = { ...r.stats, frame: r.frame, grid: r.grid }; clusterOwner = cl; }
      return clusters;
    }).catch(() => null).finally(() => { inFlight = false; });
  }

  return {
    get clusters() { return clusterOwner === getApp().cl ? clusters : null; },
    readClusters,
    /** Count a frame (FPS, CPU averages). */
    frameDone() {
      const app = getApp(), now = performance.now();
      if (lastFrame) frameGap = 0.8 * frameGap + 0.2 * (now - lastFrame);
      lastFrame = now;
      frames++;
      if (now - since >= 1000) { fps = (frames * 1000) / (now - since); frames = 0; since = now; }
      recent.push([app.last.cpuMs, app.last.lightMs, app.last.updateMs, app.last.drawMs]);
      if (recent.length > 30) recent.shift();
    },
    /** Write the panel (after frames and on a timer); starts a cluster readback at most twice a second. @param {Record<string, any>} s @param {string} [note] @param {boolean} [fixed] deterministic mode */
    render(s, note = '', fixed = false) {
      const app = getApp(), cl = app.cl;
      // At most twice a second, and no more than every third frame: in Chromium the readback's
      // getBufferSubData is a synchronous call that waits for the frames queued before it, which
      // on a software renderer takes as long as a frame.
      readClusters(Math.max(500, Math.min(6000, 3 * frameGap)));
      const info = cl.info, L = app.lights;
      const modeName = { gpu: 'GPU clustered', cpu: 'CPU-culled clustered', brute: 'brute force' }[/** @type {'gpu'} */ (s.mode)];
      const lines = [];
      lines.push(`<b>${nf.format(L.count)} lights</b> (${nf.format(L.spots)} spots) · ${modeName} · ${info.maskFormat} masks · ${app.size[0]}×${app.size[1]} px`);
      const lightWork = s.gpuLights ? 'none (lights move on the GPU)'
        : app.last.lightWrites ? `${ms(median(1))} (${nf.format(app.last.lightWrites)} lights written)` : 'none (lights still)';
      lines.push(`<b>${fixed ? 'fixed clock' : `${fps.toFixed(1)} FPS`}</b> · CPU ms/frame <b>${ms(median(0))}</b>: per-light work ${lightWork} · ` +
        `cl.update ${ms(median(2))} · drawing ${ms(median(3))}`);
      const g = cl.gpuTimes;
      if (!info.gpuTimers) lines.push('GPU ms: unavailable (this browser has no EXT_disjoint_timer_query_webgl2)');
      else if (!g) lines.push('GPU ms: waiting for the first timer results…');
      else {
        lines.push(`GPU ms: upload ${ms(g.upload, 2)} · bounds ${ms(g.lightBounds, 2)} · raster ${ms(g.lightRaster, 2)} · occupancy ${ms(g.occupancy, 2)} · compact ${ms(g.compact, 2)} = <b>${ms(g.total, 2)}</b> culling` +
          ` · shading ${ms(app.shadeMs)}${s.mode === 'cpu' ? ' (CPU mode: culling ran on the CPU, ms above are its uploads)' : ''}`);
      }
      const gr = info.grid;
      if (gr) lines.push(`grid ${gr.tilesX}×${gr.tilesY} tiles of ${gr.tileSize} px × ${gr.slices} slices = ${nf.format(gr.clusters)} clusters, capacity ${cl.capacity}`);
      const c = this.clusters;
      if (c) {
        lines.push(`lights per cluster: mean ${c.meanPerCluster.toFixed(2)} (non-empty ${c.meanPerNonEmpty.toFixed(1)}) · p99 ${c.p99PerNonEmpty} · max ${c.maxPerCluster} · ` +
          `<span class="${c.overflowed ? 'warn' : ''}">overflowing clusters ${nf.format(c.overflowed)}</span>`);
      } else lines.push('lights per cluster: reading…');
      const m = info.memory;
      if (m) {
        lines.push(`GPU memory: store ${bytes(m.lightStore)} · bounds ${bytes(m.bounds)} · tile masks ${bytes(m.tileMask)} · slice masks ${bytes(m.sliceMask)} · ` +
          `occupancy ${bytes(m.occupancy)} · records ${bytes(m.records)} = <b>${bytes(m.total)}</b> (maxLights ${nf.format(cl.maxLights)})`);
      }
      if (s.view === 'diff') {
        const d = app.diff, ref = s.mode === 'brute' ? 'GPU clustered' : 'brute force';
        lines.push(d ? `difference against ${ref}: <b>${nf.format(d.differing)}</b> of ${nf.format(d.pixels)} pixels differ (max ${d.maxDiff}/255)${d.current ? '' : ', an earlier frame'}` : `difference against ${ref}: counting…`);
      }
      if (s.volumes && L.count > MAX_OUTLINED) lines.push(`outlines: the first ${nf.format(MAX_OUTLINED)} of ${nf.format(L.count)} lights`);
      if (note) lines.push(note);
      el.innerHTML = lines.join('<br>');
    },
  };
}
