// Error of an image against the physically based reference, in output units (used in the page,
// where both images are; the runner only receives the numbers).

/**
 * Both clamped to 0..1 (what a display shows; exposure 1, linear). maxAbs: largest channel
 * difference; PSNR over all channels of all pixels (peak 1); fracPixelsOver1: fraction of pixels
 * whose largest channel difference exceeds 1/255.
 * @param {ArrayLike<number>} img RGBA, bottom row first @param {ArrayLike<number>} ref RGBA, same size
 * @param {number} [scale] 1 for float images, 1/255 for RGBA8
 */
export function imageError(img, ref, scale = 1) {
  if (img.length !== ref.length) throw new Error(`image sizes differ: ${img.length} vs ${ref.length}`);
  const c = (/** @type {number} */ v) => Math.min(1, Math.max(0, v));
  let maxAbs = 0, se = 0, over = 0;
  for (let p = 0; p < img.length; p += 4) {
    let m = 0;
    for (let k = 0; k < 3; k++) { const d = Math.abs(c(img[p + k] * scale) - c(ref[p + k])); se += d * d; if (d > m) m = d; }
    if (m > maxAbs) maxAbs = m;
    if (m > 1 / 255) over++;
  }
  const mse = se / ((img.length / 4) * 3);
  return { maxAbs, psnr: mse > 0 ? 10 * Math.log10(1 / mse) : null, fracPixelsOver1: over / (img.length / 4) };
}
