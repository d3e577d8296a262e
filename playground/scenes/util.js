// Small helpers shared by the scenes.

/**
 * Orbit parameters (target, distance, yaw, pitch) of a camera at `eye` looking at `target`.
 * yaw 0 looks along -z, positive pitch looks up.
 * @param {number[]} eye @param {number[]} target
 */
export function lookFrom(eye, target) {
  const d = [target[0] - eye[0], target[1] - eye[1], target[2] - eye[2]];
  const dist = Math.hypot(d[0], d[1], d[2]);
  return { target: target.slice(), dist, yaw: Math.atan2(d[0], -d[2]), pitch: Math.asin(d[1] / dist) };
}

/** HSV(h, 1, 1) as linear RGB: the plaza's, so both scenes colour lights alike. */
export { hue } from '../../scenes/plaza.js';
