// Onset times of IRs and fractional shifts, for onset-aligned HRIR interpolation: blending two
// lateral HRIRs whose onsets differ by a sample or two sums two delayed copies (a comb filter);
// shifting them to a common onset first and blending the aligned shapes does not.

/** Fraction of the peak magnitude that marks the onset (-12 dB). */
const ONSET_THRESHOLD = 0.25;
/** Half-width of the windowed-sinc fractional shifter, in samples. */
const HALF_WIDTH = 8;

/**
 * Onset of one IR in (fractional) samples: where |h| first reaches a quarter of its peak, refined
 * by linear interpolation between the two samples around the crossing. 0 for an all-zero IR.
 * @param {ArrayLike<number>} h
 * @param {number} [offset]  first sample
 * @param {number} [length]
 * @returns {number}
 */
export function onsetTime(h, offset = 0, length = h.length - offset) {
  let peak = 0;
  for (let t = 0; t < length; t++) peak = Math.max(peak, Math.abs(h[offset + t]));
  if (peak === 0) return 0;
  const thr = ONSET_THRESHOLD * peak;
  let prev = 0;
  for (let t = 0; t < length; t++) {
    const a = Math.abs(h[offset + t]);
    if (a >= thr) return t === 0 ? 0 : t - 1 + (thr - prev) / (a - prev);
    prev = a;
  }
  return 0;
}

/**
 * Adds gain * x delayed by `shift` samples (any real number) to out. Integer shifts are exact
 * copies; fractional ones go through a Blackman-windowed sinc (flat to about 0.8 x Nyquist).
 * @param {ArrayLike<number>} x
 * @param {number} offset  first sample of x
 * @param {number} length
 * @param {number} shift
 * @param {number} gain
 * @param {Float32Array|Float64Array} out  length samples
 */
export function addShifted(x, offset, length, shift, gain, out) {
  const whole = Math.round(shift);
  if (Math.abs(shift - whole) < 1e-9) {
    for (let t = Math.max(0, whole); t < length && t - whole < length; t++) out[t] += gain * x[offset + t - whole];
    return;
  }
  const base = Math.floor(shift);
  const frac = shift - base;
  // out[t] = sum_j x[j] k(t - j - shift); only |t - j - shift| < HALF_WIDTH contributes.
  const taps = [];
  for (let d = -HALF_WIDTH + 1; d <= HALF_WIDTH; d++) {
    const u = d - frac;
    const w = 0.42 + 0.5 * Math.cos((Math.PI * u) / HALF_WIDTH) + 0.08 * Math.cos((2 * Math.PI * u) / HALF_WIDTH);
    taps.push([base + d, (Math.sin(Math.PI * u) / (Math.PI * u)) * w]);
  }
  for (let j = 0; j < length; j++) {
    const v = gain * x[offset + j];
    if (v === 0) continue;
    for (const [lag, k] of taps) {
      const t = j + lag;
      if (t >= 0 && t < length) out[t] += v * k;
    }
  }
}
