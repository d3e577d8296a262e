// Images in Node: decode what the page read back, compare (exactly, or against a golden with
// pixelmatch), and write PNGs. Read-back rows come bottom row first (glReadPixels); PNGs and
// goldens are top row first, with alpha forced to 255 (the scenes are opaque).
import fs from 'node:fs';
import path from 'node:path';
import pixelmatch from 'pixelmatch';
import { PNG } from 'pngjs';

/**
 * @typedef {{width: number, height: number, data: Uint8Array}} Image RGBA8, top row first
 */

/** @param {string} b64 @param {number} width @param {number} height @returns {Image} */
export function fromReadback(b64, width, height) {
  const src = Buffer.from(b64, 'base64');
  if (src.length !== width * height * 4) throw new Error(`read-back has ${src.length} bytes, want ${width * height * 4}`);
  const data = new Uint8Array(src.length), row = width * 4;
  for (let y = 0; y < height; y++) data.set(src.subarray((height - 1 - y) * row, (height - y) * row), y * row);
  for (let i = 3; i < data.length; i += 4) data[i] = 255;
  return { width, height, data };
}

/** @param {string} file @returns {Image | null} */
export function readPng(file) {
  if (!fs.existsSync(file)) return null;
  const png = PNG.sync.read(fs.readFileSync(file));
  return { width: png.width, height: png.height, data: new Uint8Array(png.data) };
}

/** @param {string} file @param {Image} img */
export function writePng(file, img) {
  fs.mkdirSync(path.dirname(file), { recursive: true });
  const png = new PNG({ width: img.width, height: img.height });
  png.data = Buffer.from(img.data);
  fs.writeFileSync(file, PNG.sync.write(png));
}

/**
 * Channel statistics of two images of one size (RGB only), skipping pixels set in `ignore`.
 * @param {Image} a @param {Image} b @param {Uint8Array} [ignore] one byte per pixel
 */
export function channelDiff(a, b, ignore) {
  let maxDiff = 0, diffPixels = 0, over2 = 0, lit = 0;
  const n = a.width * a.height;
  for (let p = 0; p < n; p++) {
    if (ignore && ignore[p]) continue;
    let d = 0;
    for (let c = 0; c < 3; c++) d = Math.max(d, Math.abs(a.data[4 * p + c] - b.data[4 * p + c]));
    if (d) diffPixels++;
    if (d > 2) over2++;
    if (d > maxDiff) maxDiff = d;
    if (b.data[4 * p] + b.data[4 * p + 1] + b.data[4 * p + 2] > 0) lit++;
  }
  return { maxDiff, diffPixels, over2, pixels: n, identicalFraction: 1 - diffPixels / n, litFraction: lit / n };
}

/** A diff image: differing pixels red (brighter = larger difference), the rest a faded copy. @param {Image} a @param {Image} b */
export function diffImage(a, b) {
  const out = new Uint8Array(a.data.length);
  for (let i = 0; i < out.length; i += 4) {
    const d = Math.max(Math.abs(a.data[i] - b.data[i]), Math.abs(a.data[i + 1] - b.data[i + 1]), Math.abs(a.data[i + 2] - b.data[i + 2]));
    const grey = Math.round((a.data[i] + a.data[i + 1] + a.data[i + 2]) / 12);
    if (d) out.set([Math.min(255, 96 + 16 * d), 0, 0, 255], i); else out.set([grey, grey, grey, 255], i);
  }
  return { width: a.width, height: a.height, data: out };
}

/**
 * Golden comparison: pixelmatch (OKLab HyAB distance, anti-aliasing NOT excused: includeAA) with
 * `threshold`, then at most `maxPixels` mismatching pixels; `ignoreMask` pixels are skipped.
 * @param {Image} actual @param {Image} expected @param {{threshold: number, maxPixels: number, ignoreMask?: Uint8Array}} tol
 */
export function goldenDiff(actual, expected, tol) {
  if (actual.width !== expected.width || actual.height !== expected.height) {
    return { ok: false, mismatched: actual.width * actual.height, maxDiff: 255, diffPixels: actual.width * actual.height, diff: null };
  }
  const diff = new Uint8Array(actual.data.length);
  const mismatched = pixelmatch(actual.data, expected.data, diff, actual.width, actual.height, { threshold: tol.threshold, includeAA: true, ignoreMask: tol.ignoreMask });
  const ch = channelDiff(actual, expected, tol.ignoreMask);
  return { ok: mismatched <= tol.maxPixels, mismatched, maxDiff: ch.maxDiff, diffPixels: ch.diffPixels, diff: { width: actual.width, height: actual.height, data: diff } };
}
