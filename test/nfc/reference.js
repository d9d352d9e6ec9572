// Plain-JS reference filtering for the worklet tests: direct form I in float64, written here
// independently of src/dsp/biquadCascade.js.

/**
 * @param {{b0:number,b1:number,b2:number,a1:number,a2:number}[]} sections
 * @param {ArrayLike<number>} x
 * @returns {Float64Array}
 */
export function filterCascade(sections, x) {
  let y = Float64Array.from(x);
  for (const s of sections) {
    const out = new Float64Array(y.length);
    for (let i = 0; i < y.length; i++) {
      const x1 = i > 0 ? y[i - 1] : 0, x2 = i > 1 ? y[i - 2] : 0;
      const y1 = i > 0 ? out[i - 1] : 0, y2 = i > 1 ? out[i - 2] : 0;
      out[i] = s.b0 * y[i] + s.b1 * x1 + s.b2 * x2 - s.a1 * y1 - s.a2 * y2;
    }
    y = out;
  }
  return y;
}

/** Largest |y[i+1] - 2 y[i] + y[i-1]| for i in [start, end). */
export function maxSecondDifference(y, start, end) {
  let m = 0;
  for (let i = Math.max(1, start); i < Math.min(end, y.length - 1); i++) m = Math.max(m, Math.abs(y[i + 1] - 2 * y[i] + y[i - 1]));
  return m;
}

export function maxAbs(y, start = 0, end = y.length) {
  let m = 0;
  for (let i = start; i < end; i++) m = Math.max(m, Math.abs(y[i]));
  return m;
}
