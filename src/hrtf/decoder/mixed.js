// Mixed-order decoders: 2D order N in the horizontal plane plus first-order height (docs/conventions.md).
//
// Fitting the mixed basis to the whole sphere at once (the first design) spends the horizontal
// channels on elevated directions they cannot describe: on the KU100 the horizontal ITD error stayed
// at 62 us from N = 4 to N = 10 while 2D reached 5 us, and the sphere LSD rose with the order. On the
// horizon the mixed channels are the 2D ones up to a constant per degree (Y_m^{+-m} = c_m {sin, cos}
// m phi there, Z = 0), so the design is hierarchical instead:
//   1. the horizontal channels are the 2D decoder of order N (same method), rescaled by sqrt(2)/c_m;
//      horizontal sources are then decoded exactly as well as by 2D;
//   2. the height channel Z, zero on the horizon, is fitted to what step 1 leaves unexplained over
//      the sphere (least squares in one unknown per bin; magnitude target above the cut-on for MagLS).

import { shBasis, shMatrix } from '../../ambisonics/sh.js';
import { channelCount } from '../../ambisonics/channels.js';
import { createHrirInterpolator } from '../interpolate.js';
import { designVls } from './vls.js';
import { designMagLs, magLsSettings, magLsBlend, measuredFitGrid, meanOnset } from './magls.js';
import { virtualSpeakers } from './speakers.js';
import { spectraByBin, filterSpectra, rotatePhase, firFromSpectra } from './spectra.js';

/** ACN index of Z in the mixed set. */
const Z = 2;

/**
 * @param {import('../types.js').HrirSet} set
 * @param {number} order  1..10
 * @param {'vls'|'magls'} method
 * @param {import('./magls.js').MagLsOptions} [options]  magls only
 * @returns {{left: Float64Array[], right: Float64Array[], length: number}}
 */
export function designMixed(set, order, method, options = {}) {
  const K = channelCount('mixed', order);
  const horizontal = method === 'vls' ? designVls(set, '2D', order) : designMagLs(set, '2D', order, options);
  const n = horizontal.length;
  const map = horizontalChannelMap(order);
  /** @param {Float64Array[]} f2d @returns {Float64Array[]} */
  const toMixed = (f2d) => Array.from({ length: K }, (_, i) => {
    const out = new Float64Array(n);
    if (i === Z) return out;
    const { from, gain } = map[i];
    for (let t = 0; t < n; t++) out[t] = gain * f2d[from][t];
    return out;
  });
  const left = toMixed(horizontal.left), right = toMixed(horizontal.right);
  const z = method === 'vls' ? heightByVirtualSpeakers(set, order, left, right) : heightByMagLs(set, order, left, right, options);
  left[Z] = z.left;
  right[Z] = z.right;
  return { left, right, length: n };
}

/**
 * For each mixed channel except Z: the 2D channel it comes from and the gain sqrt(2) / c_m that
 * turns the 2D normalisation (sqrt(2) {sin, cos} m phi) into the mixed one (c_m {sin, cos} m phi on
 * the horizon). c_m is read off the mixed basis itself at azimuth 0, where the cos channels equal it.
 * @param {number} order
 * @returns {{from: number, gain: number}[]}  index Z is unused
 */
export function horizontalChannelMap(order) {
  const y = shBasis('mixed', order, 0, 0);
  const map = [{ from: 0, gain: 1 }, { from: 1, gain: Math.SQRT2 / y[3] }, { from: -1, gain: 0 }, { from: 2, gain: Math.SQRT2 / y[3] }];
  for (let m = 2; m <= order; m++) {
    const g = Math.SQRT2 / y[2 * m + 1];
    map.push({ from: 2 * m - 1, gain: g }, { from: 2 * m, gain: g });
  }
  return map;
}

/**
 * VLS: Z from the residual at the virtual loudspeakers of the paper's mixed layout (t-design of
 * degree 2N+1, HRIRs interpolated there), f_Z = sum_q Y_Z(q) r_q / sum_q Y_Z(q)^2 with
 * r_q = HRIR_q - sum_{i != Z} Y_i(q) f_i. Equal weights: a t-design integrates exactly.
 * @param {import('../types.js').HrirSet} set @param {number} order
 * @param {Float64Array[]} left @param {Float64Array[]} right  mixed filters, Z still zero
 */
function heightByVirtualSpeakers(set, order, left, right) {
  const { azimuth, elevation } = virtualSpeakers('mixed', order);
  const K = left.length, L = azimuth.length, n = left[0].length;
  const Y = shMatrix('mixed', order, azimuth, elevation);
  const interp = createHrirInterpolator(set);
  const out = { left: new Float64Array(n), right: new Float64Array(n) };
  const r = new Float64Array(n);
  let norm = 0;
  for (let q = 0; q < L; q++) {
    const yz = Y[q * K + Z];
    norm += yz * yz;
    const h = interp.hrir(azimuth[q], elevation[q]);
    for (const [hrir, filters, acc] of /** @type {const} */ ([[h.left, left, out.left], [h.right, right, out.right]])) {
      for (let t = 0; t < n; t++) r[t] = t < hrir.length ? hrir[t] : 0;
      for (let i = 0; i < K; i++) {
        const y = Y[q * K + i], f = filters[i];
        if (i !== Z) for (let t = 0; t < n; t++) r[t] -= y * f[t];
      }
      for (let t = 0; t < n; t++) acc[t] += yz * r[t];
    }
  }
  for (let t = 0; t < n; t++) { out.left[t] /= norm; out.right[t] /= norm; }
  return out;
}

/**
 * MagLS: per bin, the Z coefficient minimising sum_q w_q |T_q - (hor_q + Y_Z(q) z)|^2 + lambda |z|^2
 * on the measured grid, hor_q the horizontal channels' response at q and T_q the MagLS target
 * (H_q below the cut-on, |H_q| with the phase of hor_q plus the previous bin's z above it). The
 * same bulk-delay advance as designMagLs keeps the carried-over phase meaningful.
 * @param {import('../types.js').HrirSet} set @param {number} order
 * @param {Float64Array[]} left @param {Float64Array[]} right  mixed filters, Z still zero
 * @param {import('./magls.js').MagLsOptions} options
 */
function heightByMagLs(set, order, left, right, options) {
  const { nfft, lambda, cutOn } = magLsSettings(set, order, options);
  const n = left[0].length;
  const grid = measuredFitGrid(set);
  const M = grid.weights.length, K = left.length, bins = nfft / 2 + 1;
  const Y = shMatrix('mixed', order, grid.azimuth, grid.elevation);
  const H = spectraByBin(grid.left, grid.right, M, set.length, nfft);
  const F = filterSpectra(left, right, nfft);
  const bulk = Math.round(meanOnset(grid.left, grid.right, M, set.length));
  rotatePhase(H, bins, M, nfft, bulk);
  rotatePhase(F, bins, K, nfft, bulk);
  let norm = 0;
  for (let q = 0; q < M; q++) norm += grid.weights[q] * Y[q * K + Z] ** 2;
  const denominator = norm * (1 + lambda);
  const out = Array.from({ length: 4 }, () => new Float64Array(bins)); // L re, L im, R re, R im
  for (let k = 0; k < bins; k++) {
    const beta = k === 0 ? 0 : magLsBlend((k * set.sampleRate) / nfft, cutOn);
    for (let e = 0; e < 4; e += 2) {
      const z = heightBin(H[e], H[e + 1], F[e], F[e + 1], Y, grid.weights, k, M, K, beta,
        k > 0 ? out[e][k - 1] : 0, k > 0 ? out[e + 1][k - 1] : 0);
      out[e][k] = z[0] / denominator;
      out[e + 1][k] = k === 0 || k === bins - 1 ? 0 : z[1] / denominator;
    }
  }
  rotatePhase(out, bins, 1, nfft, -bulk);
  return {
    left: firFromSpectra(out[0], out[1], 1, bins, nfft, n)[0],
    right: firFromSpectra(out[2], out[3], 1, bins, nfft, n)[0],
  };
}

/**
 * Numerator sum_q w_q Y_Z(q) (T_q - hor_q) of one bin and ear (complex, as [re, im]).
 * @param {Float64Array} hr @param {Float64Array} hi  HRTFs, bins x M
 * @param {Float64Array} fr @param {Float64Array} fi  filter spectra, bins x K
 * @param {Float64Array} Y @param {Float64Array} w
 * @param {number} k @param {number} M @param {number} K @param {number} beta
 * @param {number} zr @param {number} zi  previous bin's Z coefficient
 * @returns {[number, number]}
 */
function heightBin(hr, hi, fr, fi, Y, w, k, M, K, beta, zr, zi) {
  let sr = 0, si = 0;
  for (let q = 0; q < M; q++) {
    let pr = 0, pi = 0;
    for (let i = 0; i < K; i++) {
      const y = Y[q * K + i];
      pr += y * fr[k * K + i]; pi += y * fi[k * K + i];
    }
    const yz = Y[q * K + Z];
    let tr = hr[k * M + q], ti = hi[k * M + q];
    if (beta > 0) {
      const mag = Math.sqrt(tr * tr + ti * ti);
      const cr = pr + yz * zr, ci = pi + yz * zi;
      const cm = Math.sqrt(cr * cr + ci * ci);
      // Where the prediction vanishes its phase means nothing: keep the measured one.
      if (cm > 1e-12) {
        tr = (1 - beta) * tr + beta * mag * (cr / cm);
        ti = (1 - beta) * ti + beta * mag * (ci / cm);
      }
    }
    sr += w[q] * yz * (tr - pr);
    si += w[q] * yz * (ti - pi);
  }
  return [sr, si];
}
