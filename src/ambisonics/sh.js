// Real spherical harmonics, ACN order, N3D, no Condon-Shortley phase (docs/conventions.md), plus the
// 2D and mixed channel sets built from them. This is the project's one implementation: encoder,
// rotation, decoder design and tests all call it.

import { channelCount } from './channels.js';

/** @typedef {import('../acoustics/types.js').AmbiType} AmbiType */

/**
 * N3D-normalised associated Legendre functions Q[n][m] = sqrt((2n+1)(n-m)!/(n+m)!) P_n^m(x) for
 * 0 <= m <= n <= maxDegree, written to `q` at index n(n+1)/2 + m.
 * The recursion runs on already normalised values, so nothing overflows: factorials of 2n would
 * lose precision beyond n of about 20, and the raw P_n^m overflow around n = 150.
 * @param {number} maxDegree
 * @param {number} x   sin(elevation)
 * @param {number} s   cos(elevation) >= 0
 * @param {Float64Array} q  length >= (maxDegree+1)(maxDegree+2)/2
 */
export function normalisedLegendre(maxDegree, x, s, q) {
  q[0] = 1;
  let diag = 1;
  for (let m = 0; m <= maxDegree; m++) {
    if (m > 0) {
      diag *= Math.sqrt((2 * m + 1) / (2 * m)) * s;
      q[(m * (m + 1)) / 2 + m] = diag;
    }
    if (m + 1 > maxDegree) break;
    let prev2 = diag;
    let prev1 = Math.sqrt(2 * m + 3) * x * diag;
    q[((m + 1) * (m + 2)) / 2 + m] = prev1;
    for (let n = m + 2; n <= maxDegree; n++) {
      const a = Math.sqrt(((2 * n + 1) * (2 * n - 1)) / ((n - m) * (n + m)));
      const b = Math.sqrt(((2 * n + 1) * (n + m - 1) * (n - m - 1)) / ((2 * n - 3) * (n - m) * (n + m)));
      const cur = a * x * prev1 - b * prev2;
      q[(n * (n + 1)) / 2 + m] = cur;
      prev2 = prev1;
      prev1 = cur;
    }
  }
}

const SQRT2 = Math.SQRT2;

/**
 * Full 3D real SH of degrees 0..maxDegree at one direction, ACN/N3D, no order limit (the t-design
 * refinement needs degree 21). Angles in radians, head or world frame alike.
 * @param {number} maxDegree  integer >= 0
 * @param {number} azimuth
 * @param {number} elevation
 * @param {Float64Array} [out]  length >= (maxDegree+1)^2
 * @returns {Float64Array}
 */
export function realSH(maxDegree, azimuth, elevation, out) {
  if (!Number.isInteger(maxDegree) || maxDegree < 0) {
    throw new RangeError(`SH degree must be a non-negative integer, got ${String(maxDegree)}`);
  }
  checkAngles(azimuth, elevation);
  const count = (maxDegree + 1) * (maxDegree + 1);
  const y = out ?? new Float64Array(count);
  if (y.length < count) throw new RangeError(`output needs ${count} entries, has ${y.length}`);
  const q = new Float64Array(((maxDegree + 1) * (maxDegree + 2)) / 2);
  // cos(elevation) clamped at 0: elevations a hair beyond +-pi/2 must not flip the sign of s.
  normalisedLegendre(maxDegree, Math.sin(elevation), Math.max(0, Math.cos(elevation)), q);
  for (let n = 0; n <= maxDegree; n++) {
    const centre = n * n + n;
    const row = (n * (n + 1)) / 2;
    y[centre] = q[row];
    for (let m = 1; m <= n; m++) {
      const g = SQRT2 * q[row + m];
      y[centre + m] = g * Math.cos(m * azimuth);
      y[centre - m] = g * Math.sin(m * azimuth);
    }
  }
  return y;
}

/**
 * Encoding coefficients of the project's channel sets (docs/conventions.md): 3D ACN/N3D; 2D
 * [1, sqrt2 sin phi, sqrt2 cos phi, ...] with elevation ignored; mixed = 3D first order then the
 * N3D sectoral pairs [Y_m^-m, Y_m^m] for m = 2..N.
 * @param {AmbiType} type
 * @param {number} order
 * @param {number} azimuth    rad
 * @param {number} elevation  rad
 * @param {Float64Array} [out]
 * @returns {Float64Array}
 */
export function shBasis(type, order, azimuth, elevation, out) {
  const count = channelCount(type, order);
  checkAngles(azimuth, elevation);
  const y = out ?? new Float64Array(count);
  if (y.length < count) throw new RangeError(`output needs ${count} entries, has ${y.length}`);
  if (type === '3D') return realSH(order, azimuth, elevation, y);
  if (type === '2D') {
    y[0] = 1;
    for (let m = 1; m <= order; m++) {
      y[2 * m - 1] = SQRT2 * Math.sin(m * azimuth);
      y[2 * m] = SQRT2 * Math.cos(m * azimuth);
    }
    return y;
  }
  realSH(1, azimuth, elevation, y);
  // Sectoral N3D terms: sqrt(2) * Q_m^m(cos el) with Q_m^m = prod_k sqrt((2k+1)/(2k)) * cos^m(el).
  const s = Math.max(0, Math.cos(elevation));
  let diag = Math.sqrt(3 / 2) * s;
  for (let m = 2; m <= order; m++) {
    diag *= Math.sqrt((2 * m + 1) / (2 * m)) * s;
    y[2 * m] = SQRT2 * diag * Math.sin(m * azimuth);
    y[2 * m + 1] = SQRT2 * diag * Math.cos(m * azimuth);
  }
  return y;
}

/**
 * Coefficients for a matrix of directions: row d holds shBasis at (azimuth[d], elevation[d]).
 * @param {AmbiType} type
 * @param {number} order
 * @param {ArrayLike<number>} azimuth
 * @param {ArrayLike<number>} elevation
 * @returns {Float64Array}  directions x channels, row-major
 */
export function shMatrix(type, order, azimuth, elevation) {
  if (azimuth.length !== elevation.length) {
    throw new RangeError(`azimuth (${azimuth.length}) and elevation (${elevation.length}) lengths differ`);
  }
  const k = channelCount(type, order);
  const out = new Float64Array(azimuth.length * k);
  for (let d = 0; d < azimuth.length; d++) {
    shBasis(type, order, azimuth[d], elevation[d], out.subarray(d * k, (d + 1) * k));
  }
  return out;
}

/**
 * @param {number} azimuth
 * @param {number} elevation
 */
function checkAngles(azimuth, elevation) {
  if (!Number.isFinite(azimuth) || !Number.isFinite(elevation)) {
    throw new RangeError(`direction must be finite radians, got azimuth ${azimuth}, elevation ${elevation}`);
  }
}
