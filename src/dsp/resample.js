// Band-limited sample-rate conversion by a rational ratio with a Kaiser-windowed sinc.
//
// Design (documented in docs/dsp.md): the stop band starts exactly at the lower of the two Nyquist
// frequencies fN, so nothing above the new Nyquist can alias (downsampling) and no image of the
// input spectrum survives (upsampling); the pass band ends at 0.82 fN (18.1 kHz for 44.1 kHz,
// 9.0 kHz for 22.05 kHz) and the stop band is 80 dB down. The kernel is evaluated at the exact
// fractional input position of every output sample, so the filter is zero-phase: no delay to
// compensate, a pulse at time t stays at t.

import { kaiserBeta, kaiserDurationSeconds, kaiserWindow } from './kaiser.js';
import { reducedRatio } from './rational.js';

export const STOPBAND_DB = 80;
export const PASSBAND_FRACTION = 0.82;

// Beyond this many table entries (up*taps) the kernel is evaluated on the fly: odd rate pairs such
// as 44100 -> 48001 have tens of thousands of phases, most of which a short signal never visits.
const MAX_TABLE = 1 << 22;

/**
 * @param {unknown} rate
 * @param {string} name
 */
function checkRate(rate, name) {
  if (typeof rate !== 'number' || !Number.isFinite(rate) || rate <= 0 || !Number.isInteger(rate)) {
    throw new RangeError(`resample: ${name} must be a positive integer sample rate in Hz, got ${String(rate)}`);
  }
}

/**
 * Filter parameters for a rate pair, in Hz and input samples.
 * @param {number} fromRate
 * @param {number} toRate
 * @returns {{cutoffHz:number, passbandHz:number, stopbandHz:number, halfWidth:number, beta:number}}
 */
export function resamplerDesign(fromRate, toRate) {
  checkRate(fromRate, 'fromRate');
  checkRate(toRate, 'toRate');
  const nyquist = Math.min(fromRate, toRate) / 2;
  const passbandHz = PASSBAND_FRACTION * nyquist;
  const transition = nyquist - passbandHz;
  const seconds = kaiserDurationSeconds(STOPBAND_DB, transition);
  return {
    cutoffHz: (passbandHz + nyquist) / 2,
    passbandHz,
    stopbandHz: nyquist,
    halfWidth: (seconds * fromRate) / 2,
    beta: kaiserBeta(STOPBAND_DB),
  };
}

/**
 * Fill `row` with the kernel taps for output phase frac (input samples after the base index):
 * row[i] weighs input sample base + i - (J - 1). Rows are scaled to sum 1 so DC passes exactly at
 * every phase (the raw windowed sinc's sum varies by ~1e-4 between phases).
 * @param {Float64Array} row
 * @param {number} frac
 * @param {number} J
 * @param {number} halfWidth
 * @param {number} normCutoff  cutoff / fromRate
 * @param {number} beta
 */
function fillRow(row, frac, J, halfWidth, normCutoff, beta) {
  let sum = 0;
  for (let i = 0; i < 2 * J; i++) {
    const t = frac - (i - (J - 1));
    const a = 2 * normCutoff * t;
    const sinc = a === 0 ? 1 : Math.sin(Math.PI * a) / (Math.PI * a);
    const w = 2 * normCutoff * sinc * kaiserWindow(t / halfWidth, beta);
    row[i] = w;
    sum += w;
  }
  for (let i = 0; i < 2 * J; i++) row[i] /= sum;
}

/**
 * Resample a signal from `fromRate` to `toRate` (both integers, Hz).
 * Output length is round(x.length * toRate / fromRate); output sample k is the band-limited input
 * evaluated at time k / toRate (samples outside the input count as zero).
 * @param {Float32Array|Float64Array} x
 * @param {number} fromRate
 * @param {number} toRate
 * @returns {Float32Array}
 */
export function resample(x, fromRate, toRate) {
  if (!(x instanceof Float32Array || x instanceof Float64Array)) {
    throw new TypeError('resample: x must be a Float32Array or Float64Array');
  }
  const design = resamplerDesign(fromRate, toRate);
  for (let i = 0; i < x.length; i++) {
    if (!Number.isFinite(x[i])) throw new RangeError(`resample: input sample ${i} is ${x[i]}, not a finite number`);
  }
  const { up, down } = reducedRatio(fromRate, toRate);
  const outLength = Math.round((x.length * up) / down);
  if (up === down) return Float32Array.from(x);

  const J = Math.ceil(design.halfWidth);
  const taps = 2 * J;
  const normCutoff = design.cutoffHz / fromRate;
  const useTable = up * taps <= MAX_TABLE;
  const table = useTable ? new Float64Array(up * taps) : null;
  const built = useTable ? new Uint8Array(up) : null;
  const scratch = new Float64Array(taps);
  const y = new Float32Array(outLength);

  for (let k = 0; k < outLength; k++) {
    const pos = k * down;
    const base = Math.floor(pos / up);
    const phase = pos - base * up;
    let row = scratch;
    let off = 0;
    if (useTable) {
      off = phase * taps;
      row = table;
      if (!built[phase]) {
        const r = table.subarray(off, off + taps);
        fillRow(r, phase / up, J, design.halfWidth, normCutoff, design.beta);
        built[phase] = 1;
      }
    } else {
      fillRow(scratch, phase / up, J, design.halfWidth, normCutoff, design.beta);
    }
    const first = base - (J - 1);
    const iStart = Math.max(0, -first);
    const iEnd = Math.min(taps, x.length - first);
    let acc = 0;
    for (let i = iStart; i < iEnd; i++) acc += row[off + i] * x[first + i];
    y[k] = acc;
  }
  return y;
}
