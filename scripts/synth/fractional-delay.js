// Band-limited fractional delay of a periodic signal: a Kaiser-windowed sinc interpolator applied
// circularly, so a delayed loop is still a seamless loop. Linear interpolation would low-pass the
// capsule signals by a delay-dependent amount (-3.9 dB at fs/4 for half a sample), which would
// colour the four channels of an array differently.

/** @param {number} x */
function besselI0(x) {
  // Power series; converges fast for the arguments a Kaiser window uses (<= ~20).
  let sum = 1;
  let term = 1;
  for (let k = 1; k < 60; k++) {
    term *= (x / (2 * k)) ** 2;
    sum += term;
    if (term < 1e-17 * sum) break;
  }
  return sum;
}

/**
 * Interpolator taps for a delay of `frac` samples (0 <= frac < 1), tap j (j = -half+1 .. half)
 * weighting x[n - j]; normalised to unit DC gain.
 * @param {number} frac
 * @param {number} half   taps each side
 * @param {number} beta   Kaiser shape
 * @returns {Float64Array}  2*half taps, index j + half - 1
 */
export function sincTaps(frac, half, beta) {
  const taps = new Float64Array(2 * half);
  const norm = besselI0(beta);
  let sum = 0;
  for (let j = -half + 1; j <= half; j++) {
    const t = j - frac;
    const sinc = t === 0 ? 1 : Math.sin(Math.PI * t) / (Math.PI * t);
    const r = t / half;
    const w = Math.abs(r) < 1 ? besselI0(beta * Math.sqrt(1 - r * r)) / norm : 0;
    taps[j + half - 1] = sinc * w;
    sum += sinc * w;
  }
  for (let i = 0; i < taps.length; i++) taps[i] /= sum;
  return taps;
}

/**
 * out[n] += gain * x(n - delay), x and out both one period of a periodic signal.
 * @param {Float64Array} out
 * @param {ArrayLike<number>} x   same length as out
 * @param {number} delay  samples, >= 0
 * @param {number} gain
 * @param {{half?: number, beta?: number}} [options]  defaults: 24 taps each side, beta 8
 */
export function addDelayedCircular(out, x, delay, gain, { half = 24, beta = 8 } = {}) {
  const n = out.length;
  if (x.length !== n) throw new Error(`addDelayedCircular: input has ${x.length} samples, output ${n}`);
  if (!(delay >= 0) || !Number.isFinite(delay)) throw new Error(`addDelayedCircular: delay must be finite and >= 0, got ${delay}`);
  const whole = Math.floor(delay);
  const taps = sincTaps(delay - whole, half, beta);
  for (let j = -half + 1; j <= half; j++) {
    const c = gain * taps[j + half - 1];
    if (c === 0) continue;
    // Source index (i - whole - j) mod n, walked in two contiguous runs.
    let src = (((-whole - j) % n) + n) % n;
    for (let i = 0; i < n; i++) {
      out[i] += c * x[src];
      if (++src === n) src = 0;
    }
  }
}
