// Interaural cues and spectral distance of a pair of ear impulse responses, for comparing a
// decoded HRIR with the measured one (scripts/report-accuracy.js).

import { fft } from '../hrtf/decoder/fft.js';

const ITD_FFT = 512;
const ITD_INTERP = 8;

/** @param {ArrayLike<number>} x */
function energy(x) {
  let e = 0;
  for (let i = 0; i < x.length; i++) e += x[i] * x[i];
  return e;
}

/**
 * Broadband interaural level difference, 10 log10(E_left / E_right), dB.
 * @param {ArrayLike<number>} left
 * @param {ArrayLike<number>} right
 * @returns {number}
 */
export function ildDb(left, right) {
  const el = energy(left), er = energy(right);
  if (!(el > 0) || !(er > 0)) throw new RangeError('ildDb: both ears need non-zero energy');
  return 10 * Math.log10(el / er);
}

/**
 * Interaural time difference: the lag (s) that maximises the cross-correlation of the two ears,
 * both low-passed by a 4th-order Butterworth at `lowpassHz`. The filter is identical on both ears,
 * so its phase cancels in the cross-spectrum L H conj(R H) = L conj(R) |H|^2, and only
 * |H|^2 = 1 / (1 + (f/fc)^8) is applied. The cross-correlation is interpolated by zero-padding its
 * spectrum 8x, then by a parabola through the top three points. Positive = the right ear lags.
 * @param {ArrayLike<number>} left
 * @param {ArrayLike<number>} right
 * @param {number} sampleRate
 * @param {{lowpassHz?: number, maxLagSeconds?: number}} [options]  defaults 1500 Hz, 1 ms
 * @returns {number} seconds
 */
export function itdSeconds(left, right, sampleRate, options = {}) {
  const fc = options.lowpassHz ?? 1500;
  const maxLag = options.maxLagSeconds ?? 0.001;
  const N = Math.max(ITD_FFT, 2 ** Math.ceil(Math.log2(2 * Math.max(left.length, right.length))));
  const lr = new Float64Array(N), li = new Float64Array(N), rr = new Float64Array(N), ri = new Float64Array(N);
  lr.set(Array.from(left).slice(0, N));
  rr.set(Array.from(right).slice(0, N));
  fft(lr, li);
  fft(rr, ri);
  const M = N * ITD_INTERP;
  const cr = new Float64Array(M), ci = new Float64Array(M);
  // Cross-spectrum R conj(L): its inverse peaks at the lag by which right follows left.
  for (let k = 0; k <= N / 2; k++) {
    const f = (k * sampleRate) / N;
    const h2 = 1 / (1 + (f / fc) ** 8);
    const w = k === N / 2 ? 0.5 : 1;
    const re = (rr[k] * lr[k] + ri[k] * li[k]) * h2 * w;
    const im = (ri[k] * lr[k] - rr[k] * li[k]) * h2 * w;
    cr[k] = re; ci[k] = im;
    if (k > 0) { cr[M - k] = re; ci[M - k] = -im; }
  }
  fft(cr, ci, true);
  const maxIdx = Math.ceil(maxLag * sampleRate * ITD_INTERP);
  let best = 0, bestVal = -Infinity;
  for (let j = -maxIdx; j <= maxIdx; j++) {
    const v = cr[(j + M) % M];
    if (v > bestVal) { bestVal = v; best = j; }
  }
  const a = cr[(best - 1 + M) % M], b = bestVal, c = cr[(best + 1) % M];
  const den = a - 2 * b + c;
  const frac = den < 0 ? (0.5 * (a - c)) / den : 0;
  return (best + frac) / (ITD_INTERP * sampleRate);
}

/**
 * Nominal third-octave centre frequencies 1000 * 2^(k/3) between fmin and fmax.
 * @param {number} fmin
 * @param {number} fmax
 * @returns {number[]}
 */
export function thirdOctaveCentres(fmin, fmax) {
  const out = [];
  for (let k = -30; k <= 30; k++) {
    const f = 1000 * 2 ** (k / 3);
    if (f >= fmin * 0.999 && f <= fmax * 1.001) out.push(f);
  }
  return out;
}

/**
 * Energy of an impulse response in each third-octave band [fc 2^-1/6, fc 2^1/6), from a
 * zero-padded FFT of size fftSize.
 * @param {ArrayLike<number>} x
 * @param {number} sampleRate
 * @param {number[]} centres
 * @param {number} [fftSize]  power of two, default 4096
 * @returns {Float64Array}
 */
export function bandEnergies(x, sampleRate, centres, fftSize = 4096) {
  const re = new Float64Array(fftSize), im = new Float64Array(fftSize);
  for (let i = 0; i < Math.min(x.length, fftSize); i++) re[i] = x[i];
  fft(re, im);
  const out = new Float64Array(centres.length);
  centres.forEach((fc, b) => {
    const lo = fc * 2 ** (-1 / 6), hi = fc * 2 ** (1 / 6);
    let e = 0;
    for (let k = Math.ceil((lo * fftSize) / sampleRate); (k * sampleRate) / fftSize < hi && k <= fftSize / 2; k++) {
      e += re[k] * re[k] + im[k] * im[k];
    }
    out[b] = e;
  });
  return out;
}

/**
 * Log-spectral distance between two sets of band energies: RMS over bands of the level
 * difference, dB. Bands where either energy is 0 are floored at 1e-20 (200 dB below unity).
 * @param {ArrayLike<number>} a
 * @param {ArrayLike<number>} b
 * @returns {number}
 */
export function logSpectralDistanceDb(a, b) {
  if (a.length !== b.length || a.length === 0) throw new RangeError('logSpectralDistanceDb: band sets must have the same, non-zero length');
  let s = 0;
  for (let i = 0; i < a.length; i++) {
    const d = 10 * Math.log10(Math.max(a[i], 1e-20) / Math.max(b[i], 1e-20));
    s += d * d;
  }
  return Math.sqrt(s / a.length);
}
