// The forward shading of glsl/brdf.glsl in float64, light by light and line by line: the CPU
// reference that the precision tests compare GPU pixels with (large worlds, origin option).

const MIN_D2 = 1e-4;

/**
 * @typedef {object} Surface64
 * @property {number[]} position @property {number[]} normal unit @property {number[]} viewDir unit, towards the eye
 * @property {number[]} albedo @property {number} roughness @property {number} metallic
 */

/** @param {number[]} a @param {number[]} b */
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
/** @param {number} x */
const sat = (x) => Math.min(1, Math.max(0, x));

/**
 * One light (a checked LightSpec: see src/lights.js checkLight) at a surface point.
 * @param {Surface64} s @param {ReturnType<typeof import('../lights.js').checkLight>} L
 * @returns {number[]} linear RGB
 */
export function shadeLight64(s, L) {
  const toL = [0, 1, 2].map((k) => L.position[k] - s.position[k]);
  const d2 = dot(toL, toL), r2 = L.range * L.range;
  if (!(d2 < r2)) return [0, 0, 0];
  const x = d2 / r2, win = 1 - x * x;
  let atten = (win * win) / Math.max(d2, MIN_D2);
  const inv = 1 / Math.sqrt(Math.max(d2, 1e-30));
  const l = toL.map((v) => v * inv);
  if (L.type === 'spot') {
    const cosO = Math.cos(L.outer), cosI = Math.cos(L.inner);
    const cd = -dot(l, L.direction);
    const k = sat((cd - cosO) / Math.max(cosI - cosO, 1e-4));
    if (k <= 0) return [0, 0, 0];
    atten *= k * k;
  }
  const NdotL = dot(s.normal, l);
  if (NdotL <= 0) return [0, 0, 0];
  const hv = l.map((v, k) => v + s.viewDir[k]), hl = Math.sqrt(dot(hv, hv));
  const h = hv.map((v) => v / hl);
  const NdotV = Math.max(dot(s.normal, s.viewDir), 1e-4), NdotH = sat(dot(s.normal, h)), VdotH = sat(dot(s.viewDir, h));
  const a = Math.max(s.roughness * s.roughness, 1e-3), a2 = a * a;
  const dd = NdotH * NdotH * (a2 - 1) + 1, D = a2 / (Math.PI * dd * dd);
  const gv = NdotL * Math.sqrt(NdotV * NdotV * (1 - a2) + a2), gl = NdotV * Math.sqrt(NdotL * NdotL * (1 - a2) + a2);
  const V = 0.5 / Math.max(gv + gl, 1e-6);
  return [0, 1, 2].map((k) => {
    const F0 = 0.04 + (s.albedo[k] - 0.04) * s.metallic;
    const F = F0 + (1 - F0) * Math.pow(1 - VdotH, 5);
    const diffuse = ((1 - F) * (1 - s.metallic) * s.albedo[k]) / Math.PI;
    return (diffuse + D * V * F) * L.color[k] * L.intensity * (atten * NdotL);
  });
}

/**
 * Every light, summed in index order.
 * @param {Surface64} s @param {ReturnType<typeof import('../lights.js').checkLight>[]} lights
 */
export function shadeAll64(s, lights) {
  const sum = [0, 0, 0];
  for (const L of lights) { const c = shadeLight64(s, L); sum[0] += c[0]; sum[1] += c[1]; sum[2] += c[2]; }
  return sum;
}
