// Independent helpers for the tests: a seeded generator, rotations built from their textbook
// definitions, Legendre polynomials and Gauss-Legendre nodes, none shared with src/.

export { rng } from '../../support/rng.js';

/** @param {number[]|Float64Array} A @param {number[]|Float64Array} B */
export function mul3(A, B) {
  const C = new Float64Array(9);
  for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) {
    let s = 0;
    for (let k = 0; k < 3; k++) s += A[i * 3 + k] * B[k * 3 + j];
    C[i * 3 + j] = s;
  }
  return C;
}

/** @param {number} a */
export const Rz = (a) => Float64Array.of(Math.cos(a), -Math.sin(a), 0, Math.sin(a), Math.cos(a), 0, 0, 0, 1);
/** @param {number} a */
export const Ry = (a) => Float64Array.of(Math.cos(a), 0, Math.sin(a), 0, 1, 0, -Math.sin(a), 0, Math.cos(a));
/** @param {number} a */
export const Rx = (a) => Float64Array.of(1, 0, 0, 0, Math.cos(a), -Math.sin(a), 0, Math.sin(a), Math.cos(a));

/** Rz(yaw) Ry(pitch) Rx(roll). @param {number} y @param {number} p @param {number} r */
export const ypr = (y, p, r) => mul3(mul3(Rz(y), Ry(p)), Rx(r));

/** @param {Float64Array} R @param {number[]} v */
export function apply3(R, v) {
  return [0, 1, 2].map((i) => R[i * 3] * v[0] + R[i * 3 + 1] * v[1] + R[i * 3 + 2] * v[2]);
}

/** @param {number} az @param {number} el */
export const toVec = (az, el) => [Math.cos(az) * Math.cos(el), Math.sin(az) * Math.cos(el), Math.sin(el)];
/** @param {number[]} v */
export const toAzEl = (v) => [Math.atan2(v[1], v[0]), Math.atan2(v[2], Math.hypot(v[0], v[1]))];

/** Uniformly random direction. @param {() => number} rand */
export function randomDirection(rand) {
  const z = 2 * rand() - 1;
  return [2 * Math.PI * rand() - Math.PI, Math.asin(z)];
}

/** Uniformly random rotation from a random unit quaternion. @param {() => number} rand */
export function randomRotation(rand) {
  const g = () => Math.sqrt(-2 * Math.log(1 - rand())) * Math.cos(2 * Math.PI * rand());
  let [w, x, y, z] = [g(), g(), g(), g()];
  const n = Math.hypot(w, x, y, z);
  w /= n; x /= n; y /= n; z /= n;
  return Float64Array.of(
    1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
    2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
    2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y));
}

/** P_n(x) by the explicit sum formula P_n(x) = 2^-n sum_k C(n,k)^2 (x-1)^(n-k) (x+1)^k. */
export function legendreP(/** @type {number} */ n, /** @type {number} */ x) {
  let s = 0, c = 1;
  for (let k = 0; k <= n; k++) {
    s += c * c * (x - 1) ** (n - k) * (x + 1) ** k;
    c = (c * (n - k)) / (k + 1);
  }
  return s / 2 ** n;
}

/**
 * Gauss-Legendre nodes and weights on [-1, 1] (weights sum to 2): Newton on the three-term
 * recursion from Tricomi's initial guesses.
 * @param {number} n
 */
export function gaussLegendre(n) {
  const x = new Float64Array(n), w = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    let z = Math.cos((Math.PI * (i + 0.75)) / (n + 0.5));
    let dp = 0;
    for (let it = 0; it < 100; it++) {
      let p0 = 1, p1 = z;
      for (let k = 2; k <= n; k++) { const p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k; p0 = p1; p1 = p2; }
      dp = (n * (z * p1 - p0)) / (z * z - 1);
      const dz = p1 / dp;
      z -= dz;
      if (Math.abs(dz) < 1e-15) break;
    }
    x[i] = z;
    w[i] = 2 / ((1 - z * z) * dp * dp);
  }
  return { x, w };
}

/**
 * Product quadrature on the sphere exact for polynomials of degree <= 2n-1: Gauss-Legendre in
 * sin(elevation), equally spaced in azimuth. Weights sum to 1 (a mean over the sphere).
 * @param {number} n
 */
export function sphereQuadrature(n) {
  const { x, w } = gaussLegendre(n);
  const A = 2 * n;
  const az = [], el = [], wt = [];
  for (let i = 0; i < n; i++) for (let a = 0; a < A; a++) {
    az.push((2 * Math.PI * a) / A);
    el.push(Math.asin(x[i]));
    wt.push(w[i] / (2 * A));
  }
  return { az, el, w: wt };
}
