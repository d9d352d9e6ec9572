// Roots of the reversed Bessel polynomials theta_n(x) = sum_k (n+k)! / ((n-k)! k! 2^k) x^(n-k),
// the denominators of Bessel filters and, scaled by c/r, the poles of the near-field terms of a
// point source (Daniel 2003, 2004). Computed once per degree and cached: they do not depend on
// distance or sample rate.

const cache = new Map();

/**
 * Coefficients of theta_n, highest power first (monic).
 * @param {number} n
 * @returns {Float64Array}
 */
export function reverseBesselCoefficients(n) {
  const c = new Float64Array(n + 1);
  c[0] = 1;
  // Ratio of consecutive terms of the sum: (n+k)(n-k+1) / (2k).
  for (let k = 1; k <= n; k++) c[k] = (c[k - 1] * (n + k) * (n - k + 1)) / (2 * k);
  return c;
}

/**
 * Value and derivative of a real polynomial (highest power first) at a complex point, by Horner.
 * @param {Float64Array} c
 * @param {number} re
 * @param {number} im
 */
function horner(c, re, im) {
  let pr = c[0], pi = 0, dr = 0, di = 0;
  for (let k = 1; k < c.length; k++) {
    const ndr = dr * re - di * im + pr;
    const ndi = dr * im + di * re + pi;
    dr = ndr; di = ndi;
    const npr = pr * re - pi * im + c[k];
    const npi = pr * im + pi * re;
    pr = npr; pi = npi;
  }
  return { pr, pi, dr, di };
}

/**
 * The n roots of theta_n by the Aberth-Ehrlich iteration (simultaneous Newton with mutual
 * repulsion, cubically convergent for simple roots, which Bessel polynomials have), returned as
 * one real root (n odd) first and then the upper-half-plane member of each conjugate pair,
 * sorted by imaginary part. The conjugates are implied.
 * @param {number} n  degree, integer 0..30
 * @returns {{real:number[], complex:{re:number, im:number}[]}}
 */
export function reverseBesselRoots(n) {
  if (!Number.isInteger(n) || n < 0 || n > 30) throw new RangeError(`reverseBesselRoots: degree must be an integer 0..30, got ${n}`);
  if (cache.has(n)) return cache.get(n);
  const c = reverseBesselCoefficients(n);
  const zr = new Float64Array(n), zi = new Float64Array(n);
  // Start on a circle of radius |c_n|^(1/n) (geometric mean of the root moduli), rotated off
  // the real axis so that no two starting points are conjugate-symmetric.
  const radius = n > 0 ? Math.pow(c[n], 1 / n) : 0;
  for (let k = 0; k < n; k++) {
    const a = (2 * Math.PI * (k + 0.25)) / n + 0.4;
    zr[k] = radius * Math.cos(a);
    zi[k] = radius * Math.sin(a);
  }
  for (let iter = 0; iter < 500; iter++) {
    let maxStep = 0;
    for (let k = 0; k < n; k++) {
      const { pr, pi, dr, di } = horner(c, zr[k], zi[k]);
      // Newton ratio w = p/p'
      const dd = dr * dr + di * di;
      const wr = (pr * dr + pi * di) / dd;
      const wi = (pi * dr - pr * di) / dd;
      // Repulsion sum s = sum_j 1/(z_k - z_j)
      let sr = 0, si = 0;
      for (let j = 0; j < n; j++) {
        if (j === k) continue;
        const ar = zr[k] - zr[j], ai = zi[k] - zi[j];
        const m = ar * ar + ai * ai;
        sr += ar / m; si -= ai / m;
      }
      // step = w / (1 - w s)
      const qr = 1 - (wr * sr - wi * si);
      const qi = -(wr * si + wi * sr);
      const qq = qr * qr + qi * qi;
      const stepR = (wr * qr + wi * qi) / qq;
      const stepI = (wi * qr - wr * qi) / qq;
      zr[k] -= stepR;
      zi[k] -= stepI;
      maxStep = Math.max(maxStep, Math.hypot(stepR, stepI) / Math.max(1, Math.hypot(zr[k], zi[k])));
    }
    if (maxStep < 1e-15) break;
  }
  const real = [];
  const complex = [];
  for (let k = 0; k < n; k++) {
    if (Math.abs(zi[k]) < 1e-9 * Math.hypot(zr[k], zi[k])) real.push(zr[k]);
    else if (zi[k] > 0) complex.push({ re: zr[k], im: zi[k] });
  }
  if (real.length !== n % 2 || complex.length !== (n - real.length) / 2) {
    throw new Error(`reverseBesselRoots: root finder did not separate the roots of degree ${n}`);
  }
  complex.sort((a, b) => a.im - b.im);
  const out = { real, complex };
  cache.set(n, out);
  return out;
}
