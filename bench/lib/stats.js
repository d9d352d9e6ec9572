// Small statistics for repeated measurements.

/** @param {number[]} xs */
export function median(xs) {
  if (!xs.length) return NaN;
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
}

/**
 * (max − min) / median: the spread reported next to every median.
 * @param {number[]} xs
 */
export function relativeSpread(xs) {
  const m = median(xs);
  return m > 0 ? (Math.max(...xs) - Math.min(...xs)) / m : NaN;
}

/**
 * Ordinary least squares y = a + b·x.
 * @param {number[]} x
 * @param {number[]} y
 * @returns {{fixed:number, slope:number, r2:number}|null} null with fewer than two distinct x
 */
export function fitLine(x, y) {
  const n = x.length;
  if (n < 2 || n !== y.length) return null;
  const mx = x.reduce((s, v) => s + v, 0) / n;
  const my = y.reduce((s, v) => s + v, 0) / n;
  let sxx = 0, sxy = 0, syy = 0;
  for (let i = 0; i < n; i++) {
    sxx += (x[i] - mx) ** 2;
    sxy += (x[i] - mx) * (y[i] - my);
    syy += (y[i] - my) ** 2;
  }
  if (!(sxx > 0)) return null;
  const slope = sxy / sxx;
  const fixed = my - slope * mx;
  const r2 = syy > 0 ? (sxy * sxy) / (sxx * syy) : 1;
  return { fixed, slope, r2 };
}
