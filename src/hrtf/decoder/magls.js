// Magnitude least squares (Schoerkhuber, Zaunschirm & Hoeldrich, "Binaural rendering of Ambisonic
// signals via magnitude least squares", DAGA 2018). Per frequency bin the SH-domain filters c(f) of
// one ear minimise sum_q w_q |y_q^T c(f) - H_q(f)|^2 + lambda |c|^2 over the measured grid. Above the
// cut-on f_c, order N cannot follow the HRTF phase, so the fit targets |H_q(f)| e^{i phi_q}, with
// phi_q the phase of the previous bin's solution at q (one iteration of the iterative MagLS per
// bin). Across a half-octave band around f_c the target blends from H to the magnitude target with
// a raised cosine, so the filters have no kink at f_c.

import { channelCount } from '../../ambisonics/channels.js';
import { shMatrix } from '../../ambisonics/sh.js';
import { createHrirInterpolator } from '../interpolate.js';
import { nextPowerOfTwo, isPowerOfTwo } from './fft.js';
import { gridWeights } from './quadrature.js';
import { leastSquaresProjector } from './least-squares.js';
import { onsetTime } from './onset.js';
import { spectraByBin, rotatePhase, firFromSpectra } from './spectra.js';

const SPEED_OF_SOUND = 343;
const HEAD_RADIUS = 0.0875;
/**
 * Below ~1.5 kHz the ITD carried by the phase is the dominant lateral cue (duplex theory), so the
 * default cut-on never drops below 2 kHz, where a 4th-order 1.5 kHz ITD analysis has lost 19 dB:
 * from N c / 2 pi r (624 Hz at N = 1) the magnitude fit doubled the KU100's ITD error
 * (93 -> 222 us) and, on MIT KEMAR, whose raw spectrum rises 30 dB up to 2 kHz, a 1.5 kHz floor
 * still flipped lateral ITDs (N = 1-2: 380 us mean error).
 */
const ITD_FLOOR_HZ = 2000;
/**
 * The phase carried over from bin to bin makes the filters' circular responses long; on a 256-point
 * grid they wrapped onto themselves (KU100, order 4: LSD 1.15 dB at 256 points, 1.05 dB at 1024).
 */
const MIN_FFT = 1024;

/**
 * Order-dependent frequency N c / (2 pi r), r = 8.75 cm, above which order N cannot follow the HRTF
 * phase (k r = N).
 * @param {number} order
 * @returns {number} Hz
 */
export function magLsCutOn(order) {
  return (order * SPEED_OF_SOUND) / (2 * Math.PI * HEAD_RADIUS);
}

/**
 * Default cut-on of the magnitude-only fit: max(N c / (2 pi r), 2 kHz).
 * @param {number} order
 * @returns {number} Hz
 */
export function defaultMagLsCutOn(order) {
  return Math.max(magLsCutOn(order), ITD_FLOOR_HZ);
}

/**
 * Weight of the magnitude target at frequency f: 0 below f_c 2^-1/4, 1 above f_c 2^1/4, a raised
 * cosine in log frequency between.
 * @param {number} f  Hz
 * @param {number} cutOn  Hz
 * @returns {number}
 */
export function magLsBlend(f, cutOn) {
  const lo = cutOn * 2 ** -0.25, hi = cutOn * 2 ** 0.25;
  if (!(f > lo)) return 0;
  if (f >= hi) return 1;
  return 0.5 - 0.5 * Math.cos((Math.PI * Math.log2(f / lo)) / Math.log2(hi / lo));
}

/**
 * @typedef {object} MagLsOptions
 * @property {number} [fftSize]         power of two >= HRIR length; default max(1024, nextPow2(2 * length))
 * @property {number} [regularization]  Tikhonov lambda relative to the mean diagonal of Y^T W Y; default 1e-2
 * @property {number} [cutOnHz]         default defaultMagLsCutOn(order)
 * @property {number} [length]          output taps; default the HRIR length
 */

/**
 * The checked settings of a MagLS design.
 * @param {import('../types.js').HrirSet} set
 * @param {number} order
 * @param {MagLsOptions} options
 * @returns {{nfft: number, lambda: number, cutOn: number, outLength: number}}
 */
export function magLsSettings(set, order, options) {
  const nfft = options.fftSize ?? nextPowerOfTwo(Math.max(2 * set.length, MIN_FFT));
  if (!isPowerOfTwo(nfft) || nfft < set.length) {
    throw new RangeError(`fftSize must be a power of two >= the HRIR length ${set.length}, got ${nfft}`);
  }
  const lambda = options.regularization ?? 1e-2;
  if (!(Number.isFinite(lambda) && lambda >= 0)) throw new RangeError(`regularization must be >= 0, got ${lambda}`);
  const cutOn = options.cutOnHz ?? defaultMagLsCutOn(order);
  // Infinity is allowed: a plain least-squares fit at every frequency.
  if (!(cutOn >= 0)) throw new RangeError(`cutOnHz must be >= 0 (Infinity: no magnitude fit), got ${cutOn}`);
  const outLength = options.length ?? set.length;
  if (!(Number.isInteger(outLength) && outLength >= 1 && outLength <= nfft)) {
    throw new RangeError(`length must be an integer from 1 to fftSize ${nfft}, got ${outLength}`);
  }
  return { nfft, lambda, cutOn, outLength };
}

/**
 * @param {import('../types.js').HrirSet} set
 * @param {import('../../acoustics/types.js').AmbiType} type  '3D' or '2D' (mixed: see mixed.js)
 * @param {number} order
 * @param {MagLsOptions} [options]
 * @returns {{left: Float64Array[], right: Float64Array[], length: number}}
 */
export function designMagLs(set, type, order, options = {}) {
  const K = channelCount(type, order);
  const { nfft, lambda, cutOn, outLength } = magLsSettings(set, order, options);

  const grid = fitGrid(set, type, order);
  const M = grid.weights.length;
  const Y = shMatrix(type, order, grid.azimuth, grid.elevation);
  const P = leastSquaresProjector(Y, grid.weights, K, lambda);
  const bins = nfft / 2 + 1;
  const H = spectraByBin(grid.left, grid.right, M, set.length, nfft);
  // The magnitude fit carries the phase over from bin to bin, so above f_c it barely turns: relative
  // to the IRs' common delay the filters would come out zero-phase, centred on t = 0 and cut in half
  // by the FIR window. Fitting time-advanced HRTFs and delaying the result by the same bulk delay
  // (the mean onset) keeps the filters centred where the HRIRs' energy is. Below f_c, a plain
  // least-squares fit, the shift cancels exactly. A whole number of samples, so the Nyquist bin
  // stays real and the two rotations invert each other exactly.
  const bulk = Math.round(meanOnset(grid.left, grid.right, M, set.length));
  rotatePhase(H, bins, M, nfft, bulk);
  // Both ears share Y and P, so they run through the same loops: each matrix entry is read once
  // for four accumulators (ear x real/imaginary). Nothing couples the ears' results.
  const C = Array.from({ length: 4 }, () => new Float64Array(bins * K)); // Lre, Lim, Rre, Rim
  const T = Array.from({ length: 4 }, () => new Float64Array(M));
  for (let k = 0; k < bins; k++) {
    const beta = k === 0 ? 0 : magLsBlend((k * set.sampleRate) / nfft, cutOn);
    const h = H.map((a) => a.subarray(k * M, (k + 1) * M));
    if (beta === 0) for (let c = 0; c < 4; c++) T[c].set(h[c]);
    else magnitudeTargets(Y, C.map((a) => a.subarray((k - 1) * K, k * K)), h, beta, M, K, T);
    project(P, T, M, K, C, k, k === 0 || k === bins - 1);
  }
  rotatePhase(C, bins, K, nfft, -bulk);
  return {
    left: firFromSpectra(C[0], C[1], K, bins, nfft, outLength),
    right: firFromSpectra(C[2], C[3], K, bins, nfft, outLength),
    length: outLength,
  };
}

/**
 * Mean onset (samples) over all IRs of both ears.
 * @param {ArrayLike<number>} left @param {ArrayLike<number>} right @param {number} M @param {number} n
 * @returns {number}
 */
export function meanOnset(left, right, M, n) {
  let sum = 0;
  for (let q = 0; q < M; q++) sum += onsetTime(left, q * n, n) + onsetTime(right, q * n, n);
  return sum / (2 * M);
}

/**
 * MagLS targets of one bin for both ears: the measured HRTF h blended (beta) into its magnitude
 * with the phase of the previous bin's fit p, evaluated at every direction.
 * Small separate functions for the hot loops: V8 optimises a function called per bin long before
 * it would replace a running loop in one large function, which made the first design 2x slower.
 * @param {Float64Array} Y  M x K
 * @param {Float64Array[]} p  previous bin's coefficients [L re, L im, R re, R im], K each
 * @param {Float64Array[]} h  this bin's spectra, M each
 * @param {number} beta
 * @param {number} M
 * @param {number} K
 * @param {Float64Array[]} T  output, M each
 */
function magnitudeTargets(Y, p, h, beta, M, K, T) {
  const [p0, p1, p2, p3] = p;
  for (let q = 0; q < M; q++) {
    let lr = 0, li = 0, rr = 0, ri = 0;
    for (let i = 0; i < K; i++) {
      const y = Y[q * K + i];
      lr += y * p0[i]; li += y * p1[i]; rr += y * p2[i]; ri += y * p3[i];
    }
    magnitudeTarget(h[0], h[1], q, lr, li, beta, T[0], T[1]);
    magnitudeTarget(h[2], h[3], q, rr, ri, beta, T[2], T[3]);
  }
}

/**
 * @param {Float64Array} hr @param {Float64Array} hi @param {number} q
 * @param {number} pr @param {number} pi @param {number} beta
 * @param {Float64Array} tr @param {Float64Array} ti
 */
function magnitudeTarget(hr, hi, q, pr, pi, beta, tr, ti) {
  // sqrt of the sum, not Math.hypot: this runs M x bins times and hypot is several times slower.
  const mag = Math.sqrt(hr[q] * hr[q] + hi[q] * hi[q]);
  const pm = Math.sqrt(pr * pr + pi * pi);
  // Where the previous fit vanishes its phase means nothing: keep the measured phase.
  const cr = pm > 1e-12 ? pr / pm : mag > 0 ? hr[q] / mag : 1;
  const ci = pm > 1e-12 ? pi / pm : mag > 0 ? hi[q] / mag : 0;
  tr[q] = (1 - beta) * hr[q] + beta * mag * cr;
  ti[q] = (1 - beta) * hi[q] + beta * mag * ci;
}

/**
 * Coefficients of bin k for both ears, c = P t.
 * @param {Float64Array} P  K x M
 * @param {Float64Array[]} T  targets, M each
 * @param {number} M @param {number} K
 * @param {Float64Array[]} C  bins x K each, written at bin k
 * @param {number} k
 * @param {boolean} realOnly  DC and Nyquist: a real filter has real values there
 */
function project(P, T, M, K, C, k, realOnly) {
  const [t0, t1, t2, t3] = T;
  for (let i = 0; i < K; i++) {
    let s0 = 0, s1 = 0, s2 = 0, s3 = 0;
    const row = i * M;
    for (let q = 0; q < M; q++) {
      const w = P[row + q];
      s0 += w * t0[q]; s1 += w * t1[q]; s2 += w * t2[q]; s3 += w * t3[q];
    }
    C[0][k * K + i] = s0; C[1][k * K + i] = realOnly ? 0 : s1;
    C[2][k * K + i] = s2; C[3][k * K + i] = realOnly ? 0 : s3;
  }
}

/**
 * The measured grid with its solid-angle (Voronoi) weights and IRs.
 * @param {import('../types.js').HrirSet} set
 * @returns {{azimuth: Float64Array, elevation: Float64Array, weights: Float64Array, left: Float64Array, right: Float64Array}}
 */
export function measuredFitGrid(set) {
  const { weights } = gridWeights(set.azimuth, set.elevation);
  return {
    azimuth: set.azimuth, elevation: set.elevation, weights,
    left: Float64Array.from(set.left), right: Float64Array.from(set.right),
  };
}

/**
 * Directions, weights and IRs the fit runs on. 3D: the measured grid. 2D: its basis ignores
 * elevation, so the fit runs on the horizon only, on equally spaced directions interpolated from
 * the set (measured ones where the grid has a horizontal ring).
 * @param {import('../types.js').HrirSet} set
 * @param {import('../../acoustics/types.js').AmbiType} type
 * @param {number} order
 */
function fitGrid(set, type, order) {
  if (type !== '2D') return measuredFitGrid(set);
  const Q = Math.max(72, 4 * (2 * order + 1));
  const interp = createHrirInterpolator(set);
  const azimuth = new Float64Array(Q), elevation = new Float64Array(Q);
  const left = new Float64Array(Q * set.length), right = new Float64Array(Q * set.length);
  for (let q = 0; q < Q; q++) {
    azimuth[q] = (2 * Math.PI * q) / Q;
    const h = interp.hrir(azimuth[q], 0);
    left.set(h.left, q * set.length);
    right.set(h.right, q * set.length);
  }
  return { azimuth, elevation, weights: new Float64Array(Q).fill(1 / Q), left, right };
}
