// Legendre polynomials P_n and the largest root of P_n: what max-rE weights are made of.

/**
 * P_0..P_maxDegree at x by Bonnet's recursion.
 * @param {number} maxDegree
 * @param {number} x
 * @returns {Float64Array}
 */
export function legendrePolynomials(maxDegree, x) {
  const p = new Float64Array(maxDegree + 1);
  p[0] = 1;
  if (maxDegree >= 1) p[1] = x;
  for (let n = 2; n <= maxDegree; n++) p[n] = ((2 * n - 1) * x * p[n - 1] - (n - 1) * p[n - 2]) / n;
  return p;
}

/**
 * Largest root of P_n (n >= 1) by Newton's method from cos(pi/(2n+2))-ish, which lies above it and
 * below 1: P_n is convex and increasing there, so Newton from the right converges monotonically.
 * @param {number} n
 * @returns {number}
 */
export function largestLegendreRoot(n) {
  if (!Number.isInteger(n) || n < 1) throw new RangeError(`Legendre degree must be an integer >= 1, got ${n}`);
  if (n === 1) return 0;
  let x = Math.cos(Math.PI / (2 * n + 2));
  for (let i = 0; i < 100; i++) {
    const p = legendrePolynomials(n, x);
    // P_n'(x) = n (x P_n - P_{n-1}) / (x^2 - 1)
    const dp = (n * (x * p[n] - p[n - 1])) / (x * x - 1);
    const step = p[n] / dp;
    x -= step;
    if (Math.abs(step) < 1e-16) break;
  }
  return x;
}
