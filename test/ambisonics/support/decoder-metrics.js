// Measurements for the decoder tests: render a plane wave through designed filters and compare it
// with the model. The DFT is written out here so the metrics do not lean on the FFT under test.
import { shBasis } from '../../../src/ambisonics/sh.js';

/**
 * Binaural IR of a plane wave from (az, el) through the filters: sum_i Y_i(az, el) f_i.
 * @param {import('../../../src/hrtf/types.js').DecoderFilters} filters
 * @param {number} az @param {number} el @param {'left'|'right'} ear
 */
export function renderPlaneWave(filters, az, el, ear) {
  const y = shBasis(filters.type, filters.order, az, el);
  const out = new Float64Array(filters.length);
  for (let i = 0; i < filters.channels; i++) {
    const f = filters[ear][i];
    for (let t = 0; t < filters.length; t++) out[t] += y[i] * f[t];
  }
  return out;
}

/**
 * |DFT| of x zero-padded to n, bins 0..n/2.
 * @param {ArrayLike<number>} x @param {number} n
 */
export function magnitude(x, n) {
  const out = new Float64Array(n / 2 + 1);
  for (let k = 0; k <= n / 2; k++) {
    let re = 0, im = 0;
    for (let t = 0; t < x.length; t++) {
      re += x[t] * Math.cos((2 * Math.PI * k * t) / n);
      im -= x[t] * Math.sin((2 * Math.PI * k * t) / n);
    }
    out[k] = Math.hypot(re, im);
  }
  return out;
}

/** @param {ArrayLike<number>} x */
export const energy = (x) => Array.prototype.reduce.call(x, (/** @type {number} */ s, /** @type {number} */ v) => s + v * v, 0);
