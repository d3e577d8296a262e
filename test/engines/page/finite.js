// Which pixels of a float read-back (RGBA32F, bottom row first) are NaN or infinite: a mask of
// one byte per pixel, top row first, and the count. Shared by main.js and three.js.

/** @param {Float32Array} px @param {number} w @param {number} h */
export function nonFiniteMask(px, w, h) {
  const mask = new Uint8Array(w * h);
  let count = 0;
  for (let y = 0; y < h; y++) for (let x = 0; x < w; x++) {
    const i = 4 * (y * w + x);
    if (!(Number.isFinite(px[i]) && Number.isFinite(px[i + 1]) && Number.isFinite(px[i + 2]))) { mask[(h - 1 - y) * w + x] = 1; count++; }
  }
  return { count, mask };
}
