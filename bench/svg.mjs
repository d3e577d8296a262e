// The two plots, written as SVG by hand (no plotting dependency): log-log axes with decade ticks,
// one polyline per series, a legend, and an optional Pareto front.

const W = 900, H = 500, M = { l: 70, r: 330, t: 40, b: 56 };
/** One colour per method, so both plots agree; our other grids take the spare colours. */
const FIXED = { 'gpu-clustered head': '#d62728', 'cpu-clustered': '#2ca02c', 'brute-force': '#9467bd', babylon: '#ff7f0e', playcanvas: '#8c564b', three: '#1f77b4' };
const SPARE = ['#e377c2', '#17becf', '#bcbd22', '#7f7f7f', '#ff9896', '#98df8a', '#c5b0d5', '#c49c94', '#9edae5', '#dbdb8d'];
const esc = (/** @type {string} */ s) => s.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;');

/**
 * @typedef {{name: string, key?: string, dash?: boolean, points: {x: number, y: number, label?: string}[]}} Series
 * @param {{title: string, subtitle: string, xLabel: string, yLabel: string, series: Series[], front?: {x: number, y: number}[], empty?: string}} o
 */
export function chart(o) {
  const pts = o.series.flatMap((s) => s.points).filter((p) => p.x > 0 && p.y > 0);
  const out = [`<svg xmlns="http://www.w3.org/2000/svg" width="${W}" height="${H}" viewBox="0 0 ${W} ${H}" font-family="sans-serif" font-size="12">`,
    `<rect width="${W}" height="${H}" fill="white"/>`, `<text x="${M.l}" y="18" font-size="15" font-weight="bold">${esc(o.title)}</text>`,
    `<text x="${M.l}" y="33" fill="#555">${esc(o.subtitle)}</text>`];
  if (!pts.length) { out.push(`<text x="${W / 2}" y="${H / 2}" text-anchor="middle">${esc(o.empty || 'no data')}</text></svg>`); return out.join('\n') + '\n'; }
  const lx = pts.map((p) => Math.log10(p.x)), ly = pts.map((p) => Math.log10(p.y));
  const x0 = Math.floor(Math.min(...lx) - 0.05), x1 = Math.ceil(Math.max(...lx) + 0.05), y0 = Math.floor(Math.min(...ly) - 0.05), y1 = Math.ceil(Math.max(...ly) + 0.05);
  const pw = W - M.l - M.r, ph = H - M.t - M.b;
  const X = (/** @type {number} */ v) => M.l + ((Math.log10(v) - x0) / (x1 - x0 || 1)) * pw;
  const Y = (/** @type {number} */ v) => M.t + ph - ((Math.log10(v) - y0) / (y1 - y0 || 1)) * ph;
  out.push(`<rect x="${M.l}" y="${M.t}" width="${pw}" height="${ph}" fill="none" stroke="#999"/>`);
  for (let d = x0; d <= x1; d++) for (const m of d < x1 ? [1, 2, 5] : [1]) {
    const v = m * 10 ** d, x = X(v).toFixed(1);
    out.push(`<line x1="${x}" y1="${M.t}" x2="${x}" y2="${M.t + ph}" stroke="${m === 1 ? '#ddd' : '#f2f2f2'}"/>`);
    if (m === 1 || x1 - x0 <= 3) out.push(`<text x="${x}" y="${M.t + ph + 16}" text-anchor="middle">${tick(v)}</text>`);
  }
  for (let d = y0; d <= y1; d++) for (const m of d < y1 ? [1, 2, 5] : [1]) {
    const v = m * 10 ** d, y = Y(v).toFixed(1);
    out.push(`<line x1="${M.l}" y1="${y}" x2="${M.l + pw}" y2="${y}" stroke="${m === 1 ? '#ddd' : '#f2f2f2'}"/>`);
    if (m === 1 || y1 - y0 <= 3) out.push(`<text x="${M.l - 6}" y="${(+y + 4).toFixed(1)}" text-anchor="end">${tick(v)}</text>`);
  }
  out.push(`<text x="${M.l + pw / 2}" y="${H - 14}" text-anchor="middle">${esc(o.xLabel)}</text>`);
  out.push(`<text transform="translate(16 ${M.t + ph / 2}) rotate(-90)" text-anchor="middle">${esc(o.yLabel)}</text>`);
  if (o.front?.length) {
    const d = o.front.map((p, i) => `${i ? 'L' : 'M'}${X(p.x).toFixed(1)} ${Y(p.y).toFixed(1)}`).join(' ');
    out.push(`<path d="${d}" fill="none" stroke="#000" stroke-width="6" stroke-opacity="0.12" stroke-linejoin="round"/>`);
    for (const p of o.front) out.push(`<circle cx="${X(p.x).toFixed(1)}" cy="${Y(p.y).toFixed(1)}" r="7" fill="none" stroke="#000" stroke-width="1.2"/>`);
  }
  let spare = 0;
  o.series.forEach((s, i) => {
    const k = Object.keys(FIXED).find((p) => (s.key || s.name).startsWith(p));
    const c = k ? FIXED[/** @type {keyof typeof FIXED} */ (k)] : SPARE[spare++ % SPARE.length], ps = s.points.filter((p) => p.x > 0 && p.y > 0);
    if (ps.length > 1) out.push(`<polyline points="${ps.map((p) => `${X(p.x).toFixed(1)},${Y(p.y).toFixed(1)}`).join(' ')}" fill="none" stroke="${c}" stroke-width="2"${s.dash ? ' stroke-dasharray="6 4"' : ''}/>`);
    for (const p of ps) {
      out.push(`<circle cx="${X(p.x).toFixed(1)}" cy="${Y(p.y).toFixed(1)}" r="3.5" fill="${c}"/>`);
      if (p.label) out.push(`<text x="${(X(p.x) + 6).toFixed(1)}" y="${(Y(p.y) - 6).toFixed(1)}" font-size="10" fill="${c}">${esc(p.label)}</text>`);
    }
    const ly = M.t + 8 + i * 18;
    out.push(`<line x1="${W - M.r + 14}" y1="${ly}" x2="${W - M.r + 38}" y2="${ly}" stroke="${c}" stroke-width="2"${s.dash ? ' stroke-dasharray="6 4"' : ''}/>`);
    out.push(`<text x="${W - M.r + 44}" y="${ly + 4}">${esc(s.name)}</text>`);
  });
  if (o.front?.length) {
    const ly = M.t + 8 + o.series.length * 18;
    out.push(`<circle cx="${W - M.r + 26}" cy="${ly}" r="7" fill="none" stroke="#000"/><text x="${W - M.r + 44}" y="${ly + 4}">Pareto front</text>`);
  }
  out.push('</svg>');
  return out.join('\n') + '\n';
}

/** @param {number} v */
function tick(v) {
  if (v >= 1e6) return `${+(v / 1e6).toPrecision(3)}M`;
  return v >= 1e3 ? `${+(v / 1e3).toPrecision(3)}k` : `${+v.toPrecision(3)}`;
}

/** Points that no other point beats in both time and error, by increasing error. @param {{x: number, y: number}[]} pts */
export function paretoFront(pts) {
  const s = pts.filter((p) => p.x > 0 && p.y > 0).sort((a, b) => a.x - b.x || a.y - b.y);
  /** @type {{x: number, y: number}[]} */ const front = [];
  for (const p of s) if (!front.length || p.y < front[front.length - 1].y) front.push(p);
  return front;
}

/** @param {any} c */
const seriesName = (c) => (c.grid?.name ? `${c.method} ${c.grid.name} (${c.grid.tileSize} px, ${c.grid.slices} slices)` : c.engine || c.method);
/** @param {any} c */
const seriesKey = (c) => (c.method === 'gpu-clustered' ? `gpu-clustered ${c.grid?.name}` : c.method);

/** Run time against error (the eps sweep, plaza, 320x180). @param {any} r */
export function timeVsError(r) {
  const n = r.summary.epsSweep.lights;
  const cs = r.cases.filter((/** @type {any} */ c) => !c.failed && c.error && c.scene === 'plaza' && c.lights === n && c.width === 320);
  /** @type {Map<string, Series>} */ const by = new Map();
  for (const c of cs.sort((/** @type {any} */ a, /** @type {any} */ b) => b.eps - a.eps)) {
    const k = seriesName(c);
    if (!by.has(k)) by.set(k, { name: k, key: seriesKey(c), points: [] });
    by.get(k)?.points.push({ x: c.error.maxAbs, y: c.msMedian, label: `1/${Math.round(1 / c.eps)}` });
  }
  const series = [...by.values()];
  return chart({
    title: `Run time against error: plaza, ${n} lights, 320x180`, subtitle: `${r.browser}, ${r.renderer.replace(/\s*\(0x[0-9A-F]+\)/i, '')}`.slice(0, 110),
    xLabel: 'max abs error vs physical reference (output units, log)', yLabel: 'ms per frame (median, log)', series,
    front: paretoFront(series.flatMap((s) => s.points)), empty: 'no eps sweep in this run',
  });
}

/** Frame time against light count (plaza solid, indoor dashed), 320x180, eps 1/16. @param {any} r */
export function timeVsLights(r) {
  const cs = r.cases.filter((/** @type {any} */ c) => !c.failed && c.msMedian && (c.tag === 'lights' || c.tag === 'engines' || c.tag === 'tiny') && c.width === (r.mode === 'tiny' ? 128 : 320));
  /** @type {Map<string, Series>} */ const by = new Map();
  for (const c of cs.sort((/** @type {any} */ a, /** @type {any} */ b) => a.lights - b.lights)) {
    const k = `${seriesName(c)}${c.scene === 'indoor' ? ', indoor' : ''}`;
    if (!by.has(k)) by.set(k, { name: k, key: seriesKey(c), dash: c.scene === 'indoor', points: [] });
    by.get(k)?.points.push({ x: c.lights, y: c.msMedian });
  }
  return chart({
    title: 'Frame time against light count (320x180)', subtitle: `plaza solid, indoor dashed; ${r.browser}, software WebGL`,
    xLabel: 'lights (log)', yLabel: 'ms per frame (median, log)', series: [...by.values()],
  });
}
