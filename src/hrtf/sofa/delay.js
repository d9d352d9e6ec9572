// Data.Delay holds a per-direction, per-ear onset in samples that the file removed from Data.IR.
// Dropping it would destroy the ITD (CIPIC: up to 181 µs), so it is put back by shifting each IR.
// Only the part common to every IR is not restored: it is pure latency, and keeping it would waste
// taps in every convolution. Integer delays shift exactly (bit-exact samples); fractional delays go
// through a Blackman-windowed sinc, and then every IR gets FRACTIONAL_PAD extra samples of delay
// so the interpolator's pre-ringing is not cut off.

import { HrtfError } from './HrtfError.js';

const HALF_WIDTH = 16;
export const FRACTIONAL_PAD = HALF_WIDTH;
/** Delays spanning more than this fraction of a second are corrupt data, not a head. */
const MAX_SPAN_SECONDS = 0.05;

/**
 * @typedef {object} DelayResult
 * @property {Float64Array[]} irs       per receiver, M*length
 * @property {number} length
 * @property {boolean} applied          some IRs were shifted relative to others
 * @property {number} minSamples        smallest stored delay
 * @property {number} maxSamples        largest stored delay
 * @property {boolean} fractional
 */

/**
 * @param {Float64Array[]} irs   per receiver, M*N, direction-major
 * @param {Float64Array} delays  M*R samples (already expanded per measurement)
 * @param {number} M
 * @param {number} N
 * @param {number} sampleRate
 * @returns {DelayResult}
 */
export function applyDelays(irs, delays, M, N, sampleRate) {
  const R = irs.length;
  let min = Infinity;
  let max = -Infinity;
  for (let i = 0; i < delays.length; i++) {
    const d = delays[i];
    if (!Number.isFinite(d)) throw new HrtfError(`Data.Delay holds a non-finite value (${d})`);
    if (d < min) min = d;
    if (d > max) max = d;
  }
  const span = max - min;
  if (span === 0) return { irs, length: N, applied: false, minSamples: min, maxSamples: max, fractional: false };
  if (span > MAX_SPAN_SECONDS * sampleRate) {
    throw new HrtfError(`Data.Delay spans ${span} samples (${(1000 * span / sampleRate).toFixed(1)} ms): HRIR delays differ by a few ms at most`);
  }
  let fractional = false;
  for (let i = 0; i < delays.length; i++) if (delays[i] - min !== Math.round(delays[i] - min)) fractional = true;
  const pad = fractional ? FRACTIONAL_PAD : 0;
  const length = N + Math.ceil(span) + 2 * pad;
  const out = irs.map(() => new Float64Array(M * length));
  for (let r = 0; r < R; r++) {
    for (let m = 0; m < M; m++) {
      const src = irs[r].subarray(m * N, (m + 1) * N);
      const dst = out[r].subarray(m * length, (m + 1) * length);
      const shift = delays[m * R + r] - min + pad;
      if (shift === Math.round(shift)) dst.set(src, shift);
      else shiftFractional(src, dst, shift);
    }
  }
  return { irs: out, length, applied: true, minSamples: min, maxSamples: max, fractional };
}

/**
 * dst[n] = Σ_k src[k]·h(n − k − shift), h a windowed sinc of half-width HALF_WIDTH.
 * @param {Float64Array} src
 * @param {Float64Array} dst
 * @param {number} shift  > HALF_WIDTH - 1 so nothing falls before index 0
 */
function shiftFractional(src, dst, shift) {
  for (let k = 0; k < src.length; k++) {
    const x = src[k];
    if (x === 0) continue;
    const centre = k + shift;
    const lo = Math.max(0, Math.ceil(centre - HALF_WIDTH));
    const hi = Math.min(dst.length - 1, Math.floor(centre + HALF_WIDTH));
    for (let n = lo; n <= hi; n++) dst[n] += x * windowedSinc(n - centre);
  }
}

function windowedSinc(t) {
  if (Math.abs(t) >= HALF_WIDTH) return 0;
  const sinc = t === 0 ? 1 : Math.sin(Math.PI * t) / (Math.PI * t);
  const p = Math.PI * (t / HALF_WIDTH + 1);
  return sinc * (0.42 - 0.5 * Math.cos(p) + 0.08 * Math.cos(2 * p));
}
