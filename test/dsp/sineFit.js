// Least-squares fit of a sinusoid of known frequency: the measuring instrument of the resampler
// tests. Solves the 2x2 normal equations exactly instead of assuming orthogonality.

/**
 * @param {ArrayLike<number>} y
 * @param {number} freq      Hz
 * @param {number} rate      Hz (the rate of y)
 * @param {number} start     first sample used
 * @param {number} end       one past the last sample used
 * @returns {{amplitude:number, residualRms:number}}
 */
export function fitSine(y, freq, rate, start, end) {
  let cc = 0, ss = 0, cs = 0, yc = 0, ys = 0;
  for (let k = start; k < end; k++) {
    const w = 2 * Math.PI * freq * k / rate;
    const c = Math.cos(w), s = Math.sin(w);
    cc += c * c; ss += s * s; cs += c * s; yc += y[k] * c; ys += y[k] * s;
  }
  const det = cc * ss - cs * cs;
  const a = (yc * ss - ys * cs) / det;
  const b = (ys * cc - yc * cs) / det;
  let r2 = 0;
  for (let k = start; k < end; k++) {
    const w = 2 * Math.PI * freq * k / rate;
    const e = y[k] - a * Math.cos(w) - b * Math.sin(w);
    r2 += e * e;
  }
  return { amplitude: Math.hypot(a, b), residualRms: Math.sqrt(r2 / (end - start)) };
}

/**
 * @param {number} freq
 * @param {number} rate
 * @param {number} length
 * @param {number} [phase]
 */
export function sine(freq, rate, length, phase = 0.3) {
  const x = new Float64Array(length);
  for (let i = 0; i < length; i++) x[i] = Math.sin(2 * Math.PI * freq * i / rate + phase);
  return x;
}

/** @param {ArrayLike<number>} y @param {number} start @param {number} end */
export function rms(y, start, end) {
  let s = 0;
  for (let k = start; k < end; k++) s += y[k] * y[k];
  return Math.sqrt(s / (end - start));
}
