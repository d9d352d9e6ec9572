// Refines Hardin & Sloane's spherical t-designs (as shipped, rounded to 0.01 degree, by
// JSAmbisonics' utils.getTdesign) until the mean of every real SH of degree 1..t over the points
// vanishes to rounding. Run once: `node src/ambisonics/tdesign-refine.js` writes tdesigns.js, a
// plain data module (a .json import would need import attributes, which plain Node requires and
// our ESLint ecmaVersion 2022 cannot parse).

import { realSH } from './sh.js';

/**
 * Mean over the points of every SH of degree 1..t: zero for an exact t-design.
 * @param {number} t
 * @param {Float64Array} xyz  unit vectors, 3 per point
 * @returns {Float64Array} length (t+1)^2 - 1
 */
export function designResidual(t, xyz) {
  const L = xyz.length / 3;
  const count = (t + 1) * (t + 1);
  const sum = new Float64Array(count);
  const y = new Float64Array(count);
  for (let q = 0; q < L; q++) {
    realSH(t, ...toAngles(xyz, q), y);
    for (let i = 1; i < count; i++) sum[i] += y[i];
  }
  const r = new Float64Array(count - 1);
  for (let i = 1; i < count; i++) r[i - 1] = sum[i] / L;
  return r;
}

/**
 * Gauss-Newton with a tiny Levenberg-Marquardt damping, in the dual (minimum-norm) form because the
 * problem is rank deficient (any rotation of a design is a design). Each point moves in its own
 * tangent plane, so poles are no special case.
 * @param {number} t
 * @param {Float64Array} start  unit vectors, 3 per point
 * @param {{iterations?:number, tolerance?:number}} [options]
 * @returns {{xyz: Float64Array, residual: number, iterations: number}}
 */
export function refineDesign(t, start, options = {}) {
  const iterations = options.iterations ?? 30;
  const tolerance = options.tolerance ?? 1e-15;
  const xyz = Float64Array.from(start);
  normalise(xyz);
  const L = xyz.length / 3;
  let r = designResidual(t, xyz);
  let best = maxAbs(r);
  let it = 0;
  for (; it < iterations && best > tolerance; it++) {
    const J = jacobian(t, xyz);
    const step = minimumNormStep(J, r, r.length, 2 * L);
    const trial = Float64Array.from(xyz);
    applyStep(trial, step);
    const rt = designResidual(t, trial);
    const e = maxAbs(rt);
    if (!(e < best)) break;
    xyz.set(trial);
    r = rt;
    best = e;
  }
  return { xyz, residual: best, iterations: it };
}

/**
 * @param {Float64Array} xyz
 * @param {number} q
 * @returns {[number, number]}
 */
function toAngles(xyz, q) {
  const x = xyz[3 * q], y = xyz[3 * q + 1], z = xyz[3 * q + 2];
  return [Math.atan2(y, x), Math.atan2(z, Math.hypot(x, y))];
}

/** @param {Float64Array} xyz */
function normalise(xyz) {
  for (let q = 0; q < xyz.length; q += 3) {
    const n = Math.hypot(xyz[q], xyz[q + 1], xyz[q + 2]);
    xyz[q] /= n; xyz[q + 1] /= n; xyz[q + 2] /= n;
  }
}

/** @param {Float64Array} r */
function maxAbs(r) {
  let m = 0;
  for (const v of r) m = Math.max(m, Math.abs(v));
  return m;
}

/**
 * Two orthonormal tangent vectors at unit vector v.
 * @param {number[]} v
 */
function tangents(v) {
  const a = Math.abs(v[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0];
  const d = a[0] * v[0] + a[1] * v[1] + a[2] * v[2];
  const e1 = [a[0] - d * v[0], a[1] - d * v[1], a[2] - d * v[2]];
  const n1 = Math.hypot(...e1);
  for (let i = 0; i < 3; i++) e1[i] /= n1;
  const e2 = [v[1] * e1[2] - v[2] * e1[1], v[2] * e1[0] - v[0] * e1[2], v[0] * e1[1] - v[1] * e1[0]];
  return [e1, e2];
}

/**
 * @param {Float64Array} xyz
 * @param {Float64Array} step  2 per point (tangent coordinates)
 */
function applyStep(xyz, step) {
  for (let q = 0; q < xyz.length / 3; q++) {
    const v = [xyz[3 * q], xyz[3 * q + 1], xyz[3 * q + 2]];
    const [e1, e2] = tangents(v);
    for (let i = 0; i < 3; i++) xyz[3 * q + i] = v[i] + step[2 * q] * e1[i] + step[2 * q + 1] * e2[i];
  }
  normalise(xyz);
}

/**
 * Central differences: the residual is a smooth polynomial of the points, and a 1e-6 step gives a
 * Jacobian good to ~1e-10 relative, plenty for Gauss-Newton's quadratic convergence.
 * @param {number} t
 * @param {Float64Array} xyz
 * @returns {Float64Array} residuals x unknowns, row-major
 */
function jacobian(t, xyz) {
  const L = xyz.length / 3;
  const count = (t + 1) * (t + 1);
  const rows = count - 1;
  const J = new Float64Array(rows * 2 * L);
  const h = 1e-6;
  const yp = new Float64Array(count);
  const ym = new Float64Array(count);
  for (let q = 0; q < L; q++) {
    const v = [xyz[3 * q], xyz[3 * q + 1], xyz[3 * q + 2]];
    const tan = tangents(v);
    for (let k = 0; k < 2; k++) {
      const e = tan[k];
      const p = Float64Array.of(v[0] + h * e[0], v[1] + h * e[1], v[2] + h * e[2]);
      const m = Float64Array.of(v[0] - h * e[0], v[1] - h * e[1], v[2] - h * e[2]);
      normalise(p);
      normalise(m);
      realSH(t, ...toAngles(p, 0), yp);
      realSH(t, ...toAngles(m, 0), ym);
      const col = 2 * q + k;
      for (let i = 1; i < count; i++) J[(i - 1) * 2 * L + col] = (yp[i] - ym[i]) / (2 * h * L);
    }
  }
  return J;
}

/**
 * delta = -J^T (J J^T + mu I)^-1 r by Cholesky.
 * @param {Float64Array} J
 * @param {Float64Array} r
 * @param {number} rows
 * @param {number} cols
 * @returns {Float64Array}
 */
function minimumNormStep(J, r, rows, cols) {
  const A = new Float64Array(rows * rows);
  for (let i = 0; i < rows; i++) {
    for (let j = 0; j <= i; j++) {
      let s = 0;
      for (let k = 0; k < cols; k++) s += J[i * cols + k] * J[j * cols + k];
      A[i * rows + j] = A[j * rows + i] = s;
    }
  }
  let maxDiag = 0;
  for (let i = 0; i < rows; i++) maxDiag = Math.max(maxDiag, A[i * rows + i]);
  for (let i = 0; i < rows; i++) A[i * rows + i] += 1e-13 * maxDiag;
  // In-place Cholesky, lower triangle.
  for (let j = 0; j < rows; j++) {
    let d = A[j * rows + j];
    for (let k = 0; k < j; k++) d -= A[j * rows + k] * A[j * rows + k];
    d = Math.sqrt(Math.max(d, 1e-300));
    A[j * rows + j] = d;
    for (let i = j + 1; i < rows; i++) {
      let s = A[i * rows + j];
      for (let k = 0; k < j; k++) s -= A[i * rows + k] * A[j * rows + k];
      A[i * rows + j] = s / d;
    }
  }
  const z = Float64Array.from(r);
  for (let i = 0; i < rows; i++) {
    for (let k = 0; k < i; k++) z[i] -= A[i * rows + k] * z[k];
    z[i] /= A[i * rows + i];
  }
  for (let i = rows - 1; i >= 0; i--) {
    for (let k = i + 1; k < rows; k++) z[i] -= A[k * rows + i] * z[k];
    z[i] /= A[i * rows + i];
  }
  const step = new Float64Array(cols);
  for (let k = 0; k < cols; k++) {
    let s = 0;
    for (let i = 0; i < rows; i++) s += J[i * cols + k] * z[i];
    step[k] = -s;
  }
  return step;
}

async function main() {
  const { default: jsa } = await import('./jsambisonics.js');
  const { writeFile } = await import('node:fs/promises');
  const designs = {};
  for (let t = 1; t <= 21; t++) {
    const deg = jsa.utils.getTdesign(t);
    const start = new Float64Array(deg.length * 3);
    deg.forEach((/** @type {number[]} */ [az, el], /** @type {number} */ q) => {
      const a = (az * Math.PI) / 180, e = (el * Math.PI) / 180;
      start.set([Math.cos(a) * Math.cos(e), Math.sin(a) * Math.cos(e), Math.sin(e)], 3 * q);
    });
    const before = maxAbs(designResidual(t, start));
    const { xyz, residual, iterations } = refineDesign(t, start);
    console.log(`t=${t}: ${deg.length} points, residual ${before.toExponential(2)} -> ${residual.toExponential(2)} in ${iterations} steps`);
    designs[t] = Array.from(xyz, (v) => Number(v.toPrecision(17)));
  }
  const out = new URL('./tdesigns.js', import.meta.url);
  await writeFile(out, '// Generated by src/ambisonics/tdesign-refine.js: do not edit.\nexport default ' + JSON.stringify({
    source: 'R. H. Hardin and N. J. A. Sloane, spherical t-designs (neilsloane.com/sphdesigns), via JSAmbisonics utils.getTdesign, refined by src/ambisonics/tdesign-refine.js',
    format: 'designs[t] = [x0, y0, z0, x1, ...] unit vectors, x front, y left, z up',
    designs,
  }) + ';\n');
  console.log(`wrote ${out.pathname}`);
}

if (typeof process !== 'undefined' && process.argv[1] && import.meta.url === new URL(`file://${process.argv[1]}`).href) {
  main();
}
