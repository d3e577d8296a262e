// Colour scales of the debug views, defined once: the heat map's stops become both the GLSL
// function plHeat and the CSS gradient of the on-page legend, so the legend cannot drift.

/** Heat map stops: [position 0..1, r, g, b]. */
export const HEAT_STOPS = [
  [0, 0.1, 0.1, 0.35], [0.15, 0.1, 0.25, 0.9], [0.35, 0, 0.7, 0.85], [0.55, 0.2, 0.85, 0.2],
  [0.75, 1, 0.85, 0], [0.9, 1, 0.35, 0], [1, 1, 0, 0],
];

/** @param {number} x */
const f = (x) => (Number.isInteger(x) ? `${x}.0` : String(x));

export const HEAT_GLSL = (() => {
  const lines = ['vec3 plHeat(float x) {', '  x = clamp(x, 0.0, 1.0);'];
  for (let i = 1; i < HEAT_STOPS.length; i++) {
    const [p0, ...c0] = HEAT_STOPS[i - 1], [p1, ...c1] = HEAT_STOPS[i];
    lines.push(`  if (x <= ${f(p1)}) return mix(vec3(${c0.map(f)}), vec3(${c1.map(f)}), (x - ${f(p0)}) / ${f(p1 - p0)});`);
  }
  lines.push(`  return vec3(${HEAT_STOPS[HEAT_STOPS.length - 1].slice(1).map(f)});`, '}');
  return lines.join('\n');
})();

/** @param {number[]} c linear-ish 0..1 rgb as written in the shader @returns {string} */
const css = (c) => `rgb(${c.map((v) => Math.round(255 * v)).join(',')})`;
const HEAT_CSS = `linear-gradient(to right, ${HEAT_STOPS.map(([p, ...c]) => `${css(c)} ${p * 100}%`).join(', ')})`;

/** @param {string} colour @param {string} label */
const swatch = (colour, label) => `<span class="sw" style="background:${colour}"></span>${label}`;

/** The same hue sequence as plHue(fract(s * 0.618)) in debug.frag. @param {number} s */
function sliceColour(s) {
  const h = (s * 0.618034) % 1, dim = s & 1 ? 0.6 : 1;
  const k = [5, 3, 1].map((n) => (n + h * 6) % 6);
  return css(k.map((v) => (1 - Math.max(0, Math.min(v, 4 - v, 1))) * dim));
}

/**
 * HTML of the legend of a view.
 * @param {Record<string, any>} s state @param {{capacity: number, sliceDepths?: number[][]}} info
 * @returns {string}
 */
export function legendHtml(s, info) {
  /** @param {string} title @param {string} right */
  const bar = (title, right) => `<div>${title}</div><div class="bar" style="background:${HEAT_CSS}"></div>` +
    `<div class="ticks"><span>0</span><span>${Math.round(s.heatMax / 2)}</span><span>${s.heatMax}${right}</span></div>`;
  switch (s.view) {
    case 'heat':
      return `${bar('lights per cluster', '+')}<div>${swatch('#f0f', 'striped: over capacity')} (${info.capacity}, walks the masks)</div>`;
    case 'slices': {
      const d = info.sliceDepths || [];
      const sw = d.slice(0, 64).map((r, i) => `<span class="sw" title="slice ${i}: ${r[0].toFixed(2)}-${Number.isFinite(r[1]) ? r[1].toFixed(2) : 'inf'} m" style="background:${sliceColour(i)}"></span>`).join('');
      const ends = d.length ? `${d[0][0].toFixed(2)} m … ${d[d.length - 1][0].toFixed(1)} m +` : '';
      return `<div>depth slices, near to far (${d.length})</div><div class="sws">${sw}</div><div>${ends}</div>`;
    }
    case 'overflow':
      return `<div>${swatch('rgb(255,38,25)', `cluster over capacity (${info.capacity})`)}</div><div>${swatch('#888', 'within capacity (lit image, grey)')}</div>`;
    case 'reach':
      if (s.reach === 'ratio') {
        return '<div>lights evaluated / lights that reach the point</div>' +
          '<div class="bar" style="background:linear-gradient(to right, rgb(25,217,51), rgb(255,230,25), rgb(255,25,13))"></div>' +
          `<div class="ticks"><span>1x</span><span>2.5x</span><span>4x+</span></div><div>${swatch('rgb(25,51,191)', 'evaluated, none reach')} ${swatch('#222', 'none')}</div>`;
      }
      return bar(s.reach === 'evaluated' ? 'lights evaluated per fragment' : 'lights that truly reach the point', '+');
    case 'diff':
      return `<div>${swatch('rgb(230,40,40)', 'pixel differs')} ${swatch('#555', 'identical')}</div>`;
    default:
      return '';
  }
}
