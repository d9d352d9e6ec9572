// Dual-band max-rE: the per-degree taper a_n (src/ambisonics/maxre.js) applied only above a
// crossover, basic (a_n = 1) below it. Full-band max-rE narrows the low-order channels' phase
// contribution too, and on the KU100 multiplied the ITD error by 2-5x (3D N = 4 MagLS: 6 -> 34 us),
// while its purpose, a tighter energy vector, concerns the range above the order's aliasing
// frequency where the decoder can no longer rebuild the sound field (Gerzon's rV/rE split).
//
// The gain G_n(f) = 1 + (a_n - 1) beta(f) is real and the same for every channel of degree n, so it
// is zero-phase: at any direction low frequencies (and with them the ITD) pass exactly as without
// max-rE. beta is a raised cosine in log frequency over one octave centred on the crossover.

import { nextPowerOfTwo, realSignal } from './fft.js';
import { filterSpectra } from './spectra.js';
import { defaultMagLsCutOn } from './magls.js';

/**
 * Default crossover: the frequency above which order N cannot follow the HRTF phase,
 * max(N c / (2 pi r), 2 kHz) (the MagLS cut-on; below ~1.5 kHz the ITD dominates).
 * @param {number} order  for 2D and mixed the horizontal order
 * @returns {number} Hz
 */
export function maxReCrossoverHz(order) {
  return defaultMagLsCutOn(order);
}

/**
 * Share of the max-rE taper at frequency f: 0 below crossover / sqrt 2, 1 above crossover * sqrt 2.
 * Crossover 0 means full band (1 everywhere, the textbook single-band taper).
 * @param {number} f  Hz
 * @param {number} crossover  Hz
 * @returns {number}
 */
export function maxReShare(f, crossover) {
  if (crossover === 0) return 1;
  const lo = crossover * Math.SQRT1_2, hi = crossover * Math.SQRT2;
  if (!(f > lo)) return 0;
  if (f >= hi) return 1;
  return 0.5 - 0.5 * Math.cos(Math.PI * Math.log2(f / lo));
}

/**
 * Applies channel weights a (one per channel) above the crossover to both ears' filters.
 * @param {{left: Float64Array[], right: Float64Array[], length: number}} filters
 * @param {Float64Array} a  per-channel max-rE weights
 * @param {number} sampleRate
 * @param {number} crossover  Hz; 0 = full band
 * @returns {{left: Float64Array[], right: Float64Array[], length: number}}
 */
export function applyDualBandWeights(filters, a, sampleRate, crossover) {
  if (!(crossover >= 0)) throw new RangeError(`maxRECrossoverHz must be >= 0 (0: full band), got ${crossover}`);
  const { length } = filters;
  if (crossover === 0) {
    /** @param {Float64Array[]} fs */
    const scale = (fs) => fs.map((h, i) => h.map((v) => a[i] * v));
    return { left: scale(filters.left), right: scale(filters.right), length };
  }
  // Room for the zero-phase smoothing kernel on both sides of the filter, so that it does not wrap
  // onto the filter itself; what it spreads before t = 0 is dropped with the circular tail.
  const nfft = nextPowerOfTwo(Math.max(4 * length, 1024));
  const bins = nfft / 2 + 1;
  const S = filterSpectra(filters.left, filters.right, nfft);
  const K = a.length;
  const share = Float64Array.from({ length: bins }, (_, k) => maxReShare((k * sampleRate) / nfft, crossover));
  const re = new Float64Array(bins), im = new Float64Array(bins);
  /** @param {Float64Array[]} fs @param {number} e */
  const weigh = (fs, e) => fs.map((h, i) => {
    // a_n = 1 (W in amplitude normalisation) leaves the filter bit-exact.
    if (a[i] === 1) return Float64Array.from(h);
    for (let k = 0; k < bins; k++) {
      const g = 1 + (a[i] - 1) * share[k];
      re[k] = g * S[e][k * K + i]; im[k] = g * S[e + 1][k * K + i];
    }
    return realSignal(re, im, nfft).slice(0, length);
  });
  return { left: weigh(filters.left, 0), right: weigh(filters.right, 2), length };
}
