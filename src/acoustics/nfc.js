// Near-field compensated HOA filters (Daniel 2003; Daniel & Moreau 2004).
//
// A point source at distance r carries, in its degree-n component, the near-field term
//   F_n(w, r) = sum_{k=0..n} (n+k)! / ((n-k)! k!) * (-j c / (2 w r))^k        (e^{+jwt} convention)
// With s = jw, -j c/(2 w r) = c/(2 r s), so s^n F_n = (c/r)^n theta_n(r s / c) with theta_n the
// reversed Bessel polynomial, i.e. F_n(s, r) = prod_k (s - q_k c / r) / s^n over its roots q_k.
// Our binaural decoder is made of HRIRs measured at radius R, which already contain F_n(., R):
// the filter that turns them into a source at r is the ratio
//   H_n(s) = F_n(s, r) / F_n(s, R) = prod_k (s - q_k c/r) / (s - q_k c/R),
// stable (Re q_k < 0), 1 at high frequency and (R/r)^n at DC. The s^n factors cancel, which is why
// the ratio is realisable while F_n alone (an n-fold integrator) is not.
//
// Digital version: each real root gives a first-order section, each conjugate pair a second-order
// one, mapped by the bilinear transform in float64. Every section is a shelf whose zero and pole
// share one angle in the s-plane. It is prewarped by scaling both by tan(wp T/2)/(wp T/2), with wp
// = |q| c / R the pole's frequency: a common scale keeps the DC gain (R/r per root) and the gain
// at fs/2 (1) exact, and the pole (the HRTF radius's corner, the same for every source) lands at
// its analogue frequency. The zero then sits slightly off; measured over n <= 15, R in [0.5, 5] m,
// r in [clamp, 1 km], the magnitude stays within 0.15 dB of the analogue filter below fs/4 at
// 48 kHz (0.7 dB at 22.05 kHz; the error scales as 1/fs^2). See docs/dsp.md.

import { reverseBesselRoots } from './besselRoots.js';

export const SPEED_OF_SOUND = 343;
// Prewarping stops growing beyond this half-angle (a shelf centred above ~0.38 fs): tan() would
// otherwise diverge at fs/2 for sources closer than any clamp allows.
const MAX_WARP_ANGLE = 1.2;

/** @typedef {{b0:number, b1:number, b2:number, a1:number, a2:number}} Biquad */

/**
 * @param {number} n
 * @param {number} r
 * @param {number} R
 * @param {string} fn
 */
function checkArgs(n, r, R, fn) {
  if (!Number.isInteger(n) || n < 0 || n > 30) throw new RangeError(`${fn}: degree n must be an integer 0..30, got ${n}`);
  if (typeof r !== 'number' || Number.isNaN(r) || r <= 0) throw new RangeError(`${fn}: source distance r must be > 0 m (Infinity = plane wave), got ${r}`);
  if (typeof R !== 'number' || !Number.isFinite(R) || R <= 0) throw new RangeError(`${fn}: reference radius R must be a finite distance > 0 m, got ${R}`);
}

/**
 * Analogue NFC response H_n(j 2 pi f) = F_n(r) / F_n(R), from the factored form.
 * @param {number} n  degree
 * @param {number} r  source distance, m (Infinity allowed)
 * @param {number} R  reference radius, m
 * @param {number} f  frequency, Hz
 * @returns {{re:number, im:number}}
 */
export function nfcAnalogResponse(n, r, R, f) {
  checkArgs(n, r, R, 'nfcAnalogResponse');
  if (typeof f !== 'number' || !Number.isFinite(f) || f < 0) throw new RangeError(`nfcAnalogResponse: frequency must be finite and >= 0 Hz, got ${f}`);
  const w = 2 * Math.PI * f;
  const { real, complex } = reverseBesselRoots(n);
  const roots = [...real.map((q) => ({ re: q, im: 0 })), ...complex, ...complex.map((q) => ({ re: q.re, im: -q.im }))];
  let hr = 1, hi = 0;
  for (const q of roots) {
    // (jw - q c/r) / (jw - q c/R)
    const nr = -q.re * SPEED_OF_SOUND / r, ni = w - q.im * SPEED_OF_SOUND / r;
    const dr = -q.re * SPEED_OF_SOUND / R, di = w - q.im * SPEED_OF_SOUND / R;
    const dd = dr * dr + di * di;
    const tr = (nr * dr + ni * di) / dd, ti = (ni * dr - nr * di) / dd;
    const h = hr * tr - hi * ti;
    hi = hr * ti + hi * tr;
    hr = h;
  }
  return { re: hr, im: hi };
}

/**
 * @param {number} qAbs  |q|
 * @param {number} R
 * @param {number} K     2 fs
 * @returns {number} common scale of the section's zero and pole
 */
function warpScale(qAbs, R, K) {
  const wm = (qAbs * SPEED_OF_SOUND) / R;
  const angle = Math.min(wm / K, MAX_WARP_ANGLE);
  return angle < 1e-8 ? 1 : Math.tan(angle) / angle;
}

/**
 * Digital NFC filter of degree n as a cascade of ceil(n/2) sections (first-order sections have
 * b2 = a2 = 0), each with gain 1 at fs/2, product of DC gains (R/r)^n.
 * @param {number} n           degree 0..30 (15 is the largest the app uses)
 * @param {number} r           source distance, m (> 0; Infinity = plane wave)
 * @param {number} R           reference radius (HRTF measurement distance), m
 * @param {number} sampleRate  Hz
 * @param {{prewarp?: boolean}} [options]  prewarp defaults to true
 * @returns {Biquad[]}
 */
export function nfcSections(n, r, R, sampleRate, options = {}) {
  checkArgs(n, r, R, 'nfcSections');
  if (typeof sampleRate !== 'number' || !Number.isFinite(sampleRate) || sampleRate <= 0) {
    throw new RangeError(`nfcSections: sampleRate must be a finite rate > 0 Hz, got ${sampleRate}`);
  }
  const prewarp = options.prewarp !== false;
  const K = 2 * sampleRate;
  const { real, complex } = reverseBesselRoots(n);
  /** @type {Biquad[]} */
  const out = [];
  if (r === R) {
    // Exactly the identity, not merely up to rounding of equal numerator and denominator.
    for (let i = 0; i < Math.ceil(n / 2); i++) out.push({ b0: 1, b1: 0, b2: 0, a1: 0, a2: 0 });
    return out;
  }
  for (const q of real) {
    const k = prewarp ? warpScale(Math.abs(q), R, K) : 1;
    const z = (k * q * SPEED_OF_SOUND) / r;
    const p = (k * q * SPEED_OF_SOUND) / R;
    const d = K - p;
    out.push({ b0: (K - z) / d, b1: -(K + z) / d, b2: 0, a1: -(K + p) / d, a2: 0 });
  }
  for (const q of complex) {
    const qAbs = Math.hypot(q.re, q.im);
    const k = prewarp ? warpScale(qAbs, R, K) : 1;
    const zr = (k * q.re * SPEED_OF_SOUND) / r, zAbs = (k * qAbs * SPEED_OF_SOUND) / r;
    const pr = (k * q.re * SPEED_OF_SOUND) / R, pAbs = (k * qAbs * SPEED_OF_SOUND) / R;
    // s^2 + B1 s + B0 over s^2 + A1 s + A0
    const B1 = -2 * zr, B0 = zAbs * zAbs;
    const A1 = -2 * pr, A0 = pAbs * pAbs;
    const K2 = K * K;
    const D = K2 + A1 * K + A0;
    out.push({
      b0: (K2 + B1 * K + B0) / D,
      b1: (2 * (B0 - K2)) / D,
      b2: (K2 - B1 * K + B0) / D,
      a1: (2 * (A0 - K2)) / D,
      a2: (K2 - A1 * K + A0) / D,
    });
  }
  return out;
}

/**
 * Smallest distance the NFC filters are designed for. The degree-n filter boosts low frequencies
 * by (R/r)^n, without bound as r -> 0 (a point source's near field is singular at the source), and
 * the highest degree boosts most; bounding (R/r)^order by maxBoostDb gives
 *   r >= R * 10^(-maxBoostDb / (20 * order)).
 * Sources farther than R are never changed (their filters cut, not boost).
 * @param {number} r            distance, m (>= 0; Infinity allowed)
 * @param {number} R            reference radius, m
 * @param {number} order        highest degree in use (0 = no NFC: r is returned as is)
 * @param {number} [maxBoostDb] default 24
 * @returns {number}
 */
export function clampNfcDistance(r, R, order, maxBoostDb = 24) {
  if (typeof r !== 'number' || Number.isNaN(r) || r < 0) throw new RangeError(`clampNfcDistance: distance must be >= 0 m, got ${r}`);
  if (typeof R !== 'number' || !Number.isFinite(R) || R <= 0) throw new RangeError(`clampNfcDistance: reference radius must be a finite distance > 0 m, got ${R}`);
  if (!Number.isInteger(order) || order < 0) throw new RangeError(`clampNfcDistance: order must be an integer >= 0, got ${order}`);
  if (typeof maxBoostDb !== 'number' || !Number.isFinite(maxBoostDb) || maxBoostDb < 0) {
    throw new RangeError(`clampNfcDistance: maxBoostDb must be finite and >= 0, got ${maxBoostDb}`);
  }
  if (order === 0) return r;
  return Math.max(r, nfcMinDistance(R, order, maxBoostDb));
}

/**
 * The bound itself: R * 10^(-maxBoostDb / (20 * order)).
 * @param {number} R
 * @param {number} order  >= 1
 * @param {number} [maxBoostDb]
 * @returns {number}
 */
export function nfcMinDistance(R, order, maxBoostDb = 24) {
  return R * Math.pow(10, -maxBoostDb / (20 * order));
}
