// Frequency-domain plumbing shared by the MagLS fit and the mixed-order height fit: spectra of many
// IRs stored bin-major, a common circular time shift, and the way back to FIR filters.

import { fft, realSignal } from './fft.js';

/**
 * Spectra of both ears' IRs, stored bin-major (bin k holds all directions contiguously) for the fit
 * loops. One complex FFT per direction carries both ears: with z = l + i r,
 * L[k] = (Z[k] + conj Z[n-k]) / 2 and R[k] = (Z[k] - conj Z[n-k]) / 2i.
 * @param {ArrayLike<number>} left  M x n
 * @param {ArrayLike<number>} right
 * @param {number} M
 * @param {number} n  taps per IR
 * @param {number} nfft
 * @returns {Float64Array[]}  [L re, L im, R re, R im], each bins x M
 */
export function spectraByBin(left, right, M, n, nfft) {
  const bins = nfft / 2 + 1;
  const out = Array.from({ length: 4 }, () => new Float64Array(bins * M));
  const [lr, li, rr, ri] = out;
  const zr = new Float64Array(nfft), zi = new Float64Array(nfft);
  const taps = Math.min(n, nfft);
  for (let q = 0; q < M; q++) {
    zr.fill(0); zi.fill(0);
    for (let t = 0; t < taps; t++) { zr[t] = left[q * n + t]; zi[t] = right[q * n + t]; }
    fft(zr, zi);
    for (let k = 0; k < bins; k++) {
      const j = k === 0 ? 0 : nfft - k;
      const idx = k * M + q;
      lr[idx] = 0.5 * (zr[k] + zr[j]); li[idx] = 0.5 * (zi[k] - zi[j]);
      rr[idx] = 0.5 * (zi[k] + zi[j]); ri[idx] = -0.5 * (zr[k] - zr[j]);
    }
  }
  return out;
}

/**
 * Filters (one array per channel, both ears) as bin-major spectra, the layout of spectraByBin.
 * @param {ArrayLike<number>[]} left  K filters
 * @param {ArrayLike<number>[]} right
 * @param {number} nfft
 * @returns {Float64Array[]}  [L re, L im, R re, R im], each bins x K
 */
export function filterSpectra(left, right, nfft) {
  const K = left.length;
  const n = left[0].length;
  const l = new Float64Array(K * n), r = new Float64Array(K * n);
  for (let i = 0; i < K; i++) { l.set(left[i], i * n); r.set(right[i], i * n); }
  return spectraByBin(l, r, K, n, nfft);
}

/**
 * Multiplies bin-major spectra [L re, L im, R re, R im] (bins x count) by e^{+i 2 pi k advance / nfft},
 * i.e. advances them circularly by `advance` samples (negative: delays). An integer keeps the
 * Nyquist bin real and makes opposite shifts invert each other exactly.
 * @param {Float64Array[]} S @param {number} bins @param {number} count @param {number} nfft @param {number} advance
 */
export function rotatePhase(S, bins, count, nfft, advance) {
  for (let k = 0; k < bins; k++) {
    const a = (2 * Math.PI * k * advance) / nfft;
    const c = Math.cos(a), s = Math.sin(a);
    for (let e = 0; e < 4; e += 2) {
      const re = S[e], im = S[e + 1];
      for (let j = k * count; j < (k + 1) * count; j++) {
        const r = re[j], i = im[j];
        re[j] = r * c - i * s;
        im[j] = r * s + i * c;
      }
    }
  }
}

/**
 * Back to FIR: inverse FFT, keep the first `length` taps and fade the last eighth out with a
 * half-Hann window, so truncating the tail of the circular response does not leave a step.
 * @param {Float64Array} Cre  bins x K
 * @param {Float64Array} Cim
 * @param {number} K
 * @param {number} bins
 * @param {number} nfft
 * @param {number} length
 * @returns {Float64Array[]}
 */
export function firFromSpectra(Cre, Cim, K, bins, nfft, length) {
  const fade = Math.max(1, Math.floor(length / 8));
  const out = [];
  const re = new Float64Array(bins), im = new Float64Array(bins);
  for (let i = 0; i < K; i++) {
    for (let k = 0; k < bins; k++) { re[k] = Cre[k * K + i]; im[k] = Cim[k * K + i]; }
    const x = realSignal(re, im, nfft);
    const h = new Float64Array(length);
    for (let t = 0; t < length; t++) {
      const fromEnd = length - 1 - t;
      h[t] = x[t] * (fromEnd < fade ? 0.5 - 0.5 * Math.cos((Math.PI * (fromEnd + 0.5)) / fade) : 1);
    }
    out.push(h);
  }
  return out;
}
