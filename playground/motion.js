// Light motion, one closed-form function of time written twice: in JS for CPU lights (the
// frame loop writes every light through cl.setLights) and in GLSL for GPU lights (a transform
// feedback pass writes the light store layout, the CPU does nothing per light). Closed form, so
// a frame at time t is the same however many frames led to it (the deterministic mode relies
// on that). float32 (GLSL) and float64 (JS) round differently: the two agree to ~1e-6 m.
//   theta = speed * t + phase
//   position = base + (R (cos theta - cos phase), A (sin 2 theta - sin 2 phase), R (sin theta - sin phase))
//   direction (spots) = normalize(base direction + 0.3 (cos theta, 0, sin theta) - 0.3 (cos phase, 0, sin phase))

import { LIGHT_FLOATS, POINT_MARK } from 'webgl-clustered-lights';

/** 4 floats per light: phase, orbit radius R (m), angular speed (rad/s), vertical amplitude A (m). */
export const MOTION_FLOATS = 4;

/**
 * Move one light to time t. `out` gets the position, `dir` the spot direction (unit).
 * @param {Float32Array} base packed store layout (LIGHT_FLOATS per light, unit directions)
 * @param {Float32Array} motion @param {number} i @param {number} t
 * @param {number[]} out @param {number[]} dir
 */
export function moveLight(base, motion, i, t, out, dir) {
  const b = i * LIGHT_FLOATS, m = i * MOTION_FLOATS;
  const phase = motion[m], R = motion[m + 1], w = motion[m + 2], A = motion[m + 3];
  const th = w * t + phase;
  const c = Math.cos(th) - Math.cos(phase), s = Math.sin(th) - Math.sin(phase);
  out[0] = base[b] + R * c;
  out[1] = base[b + 1] + A * (Math.sin(2 * th) - Math.sin(2 * phase));
  out[2] = base[b + 2] + R * s;
  if (base[b + 7] !== POINT_MARK) { // a spot (point lights store POINT_MARK as cosOuter)
    const x = base[b + 8] + 0.3 * c, y = base[b + 9], z = base[b + 10] + 0.3 * s;
    const l = Math.hypot(x, y, z) || 1;
    dir[0] = x / l; dir[1] = y / l; dir[2] = z / l;
  }
}

/** The same in GLSL: reads a0 (position, range), a2 (direction, cosInner), motion; writes p, d. */
export const MOTION_GLSL = `
void moveLight(vec4 a0, vec4 a1, vec4 a2, vec4 motion, float t, out vec3 p, out vec3 d) {
  float th = motion.z * t + motion.x;
  float c = cos(th) - cos(motion.x), s = sin(th) - sin(motion.x);
  p = a0.xyz + vec3(motion.y * c, motion.w * (sin(2.0 * th) - sin(2.0 * motion.x)), motion.y * s);
  d = a2.xyz;
  if (a1.w != ${POINT_MARK.toFixed(1)}) { // a spot: point lights store POINT_MARK
    vec3 v = a2.xyz + 0.3 * vec3(c, 0.0, s);
    d = v / max(length(v), 1e-20);
  }
}
`;
