// Library bugs the engine suite has found and that are not fixed yet. A known issue does not
// hide anything: its scenes still must equal brute force and the CPU lists exactly, the issue
// must still reproduce (when it stops, the test fails and asks to delete the entry), and the
// golden comparison skips only the pixels the issue breaks (the non-finite ones).

/**
 * @typedef {object} KnownIssue
 * @property {string} id
 * @property {string[]} engines
 * @property {string[]} scenes
 * @property {string} what
 */

/** @type {KnownIssue[]} */
export const KNOWN_ISSUES = [
  // brdf-pow-negative-nan (NaN where a light sits at the eye on Mesa) was fixed in glsl/brdf.glsl:
  // VdotH and NdotH are clamped to [0, 1] before pow().
];

/** @param {string} engine @param {string} scene @returns {KnownIssue | undefined} */
export function knownIssue(engine, scene) {
  return KNOWN_ISSUES.find((k) => k.engines.includes(engine) && k.scenes.includes(scene));
}
