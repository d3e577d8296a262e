// Procedural meshes (no downloads): interleaved position/normal triangles.

/**
 * @typedef {{position: number[], normal: number[]}} MeshArrays
 */

/** @returns {MeshArrays} */
export function emptyMesh() { return { position: [], normal: [] }; }

/**
 * Axis-aligned box, outward normals.
 * @param {MeshArrays} m @param {number[]} c centre @param {number[]} s full size
 */
export function addBox(m, c, s) {
  const h = [s[0] / 2, s[1] / 2, s[2] / 2];
  const faces = [
    [[1, 0, 0], [0, 1, 0], [0, 0, 1]], [[-1, 0, 0], [0, 0, 1], [0, 1, 0]],
    [[0, 1, 0], [0, 0, 1], [1, 0, 0]], [[0, -1, 0], [1, 0, 0], [0, 0, 1]],
    [[0, 0, 1], [1, 0, 0], [0, 1, 0]], [[0, 0, -1], [0, 1, 0], [1, 0, 0]],
  ];
  for (const [n, a, b] of faces) {
    /** @param {number} sa @param {number} sb */
    const corner = (sa, sb) => [0, 1, 2].map((k) => c[k] + h[k] * (n[k] + sa * a[k] + sb * b[k]));
    const q = [corner(-1, -1), corner(1, -1), corner(1, 1), corner(-1, 1)];
    for (const i of [0, 1, 2, 0, 2, 3]) { m.position.push(...q[i]); m.normal.push(...n); }
  }
  return m;
}

/**
 * Horizontal quad at height y, normal +Y, split into n x n cells (small triangles keep the
 * interpolated positions accurate far from the camera).
 * @param {MeshArrays} m @param {number} size @param {number} y @param {number} [n]
 */
export function addGround(m, size, y = 0, n = 8) {
  const step = size / n, o = -size / 2;
  for (let i = 0; i < n; i++) for (let j = 0; j < n; j++) {
    const x0 = o + i * step, z0 = o + j * step, x1 = x0 + step, z1 = z0 + step;
    for (const [x, z] of [[x0, z0], [x0, z1], [x1, z1], [x0, z0], [x1, z1], [x1, z0]]) { m.position.push(x, y, z); m.normal.push(0, 1, 0); }
  }
  return m;
}

/**
 * Vertical wall facing `normal` (one of +-X, +-Z).
 * @param {MeshArrays} m @param {number[]} c centre @param {number} w width @param {number} h height @param {number[]} normal
 */
export function addWall(m, c, w, h, normal) {
  const t = normal[0] !== 0 ? [0, 0, normal[0]] : [-normal[2], 0, 0];
  /** @param {number} a @param {number} b */
  const p = (a, b) => [c[0] + t[0] * a * w / 2, c[1] + b * h / 2, c[2] + t[2] * a * w / 2];
  const q = [p(-1, -1), p(1, -1), p(1, 1), p(-1, 1)];
  for (const i of [0, 1, 2, 0, 2, 3]) { m.position.push(...q[i]); m.normal.push(...normal); }
  return m;
}
