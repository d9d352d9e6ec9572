// Sound-field rotation in the SH domain: per-degree blocks that map coefficients of a field to the
// coefficients of the same field turned by R (a source at v ends up at R v).
// 3D: Ivanic & Ruedenberg's recursion (J. Phys. Chem. 100, 1996; errata 102, 1998), which builds
// degree n from degree n-1 and the first-order block, exact to rounding and free of Euler angles,
// so pitch +-90 degrees is no special case. 2D and mixed: rotation about z only.

import { checkTypeOrder } from './channels.js';

/** @typedef {import('../acoustics/types.js').AmbiType} AmbiType */
/** @typedef {{degree:number, channels:number[], matrix:Float64Array}} RotationBlock */

/**
 * @param {AmbiType} type
 * @param {number} order
 * @param {ArrayLike<number>} R  3x3 row-major rotation matrix
 * @returns {RotationBlock[]}  out[channels[i]] = sum_j matrix[i*k + j] * in[channels[j]]
 */
export function rotationBlocks(type, order, R) {
  checkTypeOrder(type, order);
  checkRotation(R);
  if (type === '3D') return rotationBlocks3D(order, R);
  const psi = Math.atan2(R[3], R[0]);
  /** @type {RotationBlock[]} */
  const blocks = [];
  for (let m = 1; m <= order; m++) {
    let channels;
    if (type === '2D') channels = [2 * m - 1, 2 * m];
    else channels = m === 1 ? [1, 3] : [2 * m, 2 * m + 1];
    // Channels are [sin m phi, cos m phi]; phi -> phi + psi.
    const c = Math.cos(m * psi);
    const s = Math.sin(m * psi);
    blocks.push({ degree: m, channels, matrix: Float64Array.of(c, s, -s, c) });
  }
  return blocks;
}

/**
 * Applies blocks to one coefficient vector (channels not in any block are copied).
 * @param {RotationBlock[]} blocks
 * @param {ArrayLike<number>} input
 * @param {Float64Array} [out]
 * @returns {Float64Array}
 */
export function applyRotation(blocks, input, out) {
  const y = out ?? new Float64Array(input.length);
  for (let i = 0; i < input.length; i++) y[i] = input[i];
  for (const { channels, matrix } of blocks) {
    const k = channels.length;
    for (let i = 0; i < k; i++) {
      let acc = 0;
      for (let j = 0; j < k; j++) acc += matrix[i * k + j] * input[channels[j]];
      y[channels[i]] = acc;
    }
  }
  return y;
}

/**
 * @param {number} order
 * @param {ArrayLike<number>} R
 * @returns {RotationBlock[]}
 */
function rotationBlocks3D(order, R) {
  /** @type {RotationBlock[]} */
  const blocks = [];
  if (order < 1) return blocks;
  // First-order channels are (y, z, x) in ACN order, so the block is R permuted.
  const perm = [1, 2, 0];
  const r1 = new Float64Array(9);
  for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) r1[i * 3 + j] = R[perm[i] * 3 + perm[j]];
  blocks.push({ degree: 1, channels: [1, 2, 3], matrix: r1 });
  /** @type {Float64Array} */
  let prev = r1;
  for (let l = 2; l <= order; l++) {
    const cur = nextDegree(l, r1, prev);
    const channels = [];
    for (let m = -l; m <= l; m++) channels.push(l * l + l + m);
    blocks.push({ degree: l, channels, matrix: cur });
    prev = cur;
  }
  return blocks;
}

/**
 * Degree-l block from the first-order block r1 and the degree l-1 block prev (indices m + l).
 * @param {number} l
 * @param {Float64Array} r1
 * @param {Float64Array} prev
 * @returns {Float64Array}
 */
function nextDegree(l, r1, prev) {
  const size = 2 * l + 1;
  const ps = 2 * l - 1;
  const out = new Float64Array(size * size);
  const R1 = (/** @type {number} */ i, /** @type {number} */ j) => r1[(i + 1) * 3 + (j + 1)];
  const Rp = (/** @type {number} */ a, /** @type {number} */ b) => prev[(a + l - 1) * ps + (b + l - 1)];
  const P = (/** @type {number} */ i, /** @type {number} */ a, /** @type {number} */ b) => {
    if (b === l) return R1(i, 1) * Rp(a, l - 1) - R1(i, -1) * Rp(a, -l + 1);
    if (b === -l) return R1(i, 1) * Rp(a, -l + 1) + R1(i, -1) * Rp(a, l - 1);
    return R1(i, 0) * Rp(a, b);
  };
  for (let m = -l; m <= l; m++) {
    const am = Math.abs(m);
    const d = m === 0 ? 1 : 0;
    for (let n = -l; n <= l; n++) {
      const denom = Math.abs(n) < l ? (l + n) * (l - n) : 2 * l * (2 * l - 1);
      const u = Math.sqrt(((l + m) * (l - m)) / denom);
      const v = 0.5 * Math.sqrt(((1 + d) * (l + am - 1) * (l + am)) / denom) * (1 - 2 * d);
      const w = -0.5 * Math.sqrt(((l - am - 1) * (l - am)) / denom) * (1 - d);
      let acc = 0;
      if (u !== 0) acc += u * P(0, m, n);
      if (v !== 0) {
        let V;
        if (m === 0) V = P(1, 1, n) + P(-1, -1, n);
        else if (m > 0) V = P(1, m - 1, n) * Math.sqrt(1 + (m === 1 ? 1 : 0)) - P(-1, -m + 1, n) * (m === 1 ? 0 : 1);
        else V = P(1, m + 1, n) * (m === -1 ? 0 : 1) + P(-1, -m - 1, n) * Math.sqrt(1 + (m === -1 ? 1 : 0));
        acc += v * V;
      }
      if (w !== 0) {
        const W = m > 0 ? P(1, m + 1, n) + P(-1, -m - 1, n) : P(1, m - 1, n) - P(-1, -m + 1, n);
        acc += w * W;
      }
      out[(m + l) * size + (n + l)] = acc;
    }
  }
  return out;
}

/**
 * Rejects anything that is not (to 1e-6) a proper rotation: a reflection or a scaled matrix would
 * silently turn the field inside out or change its level.
 * @param {ArrayLike<number>} R
 */
function checkRotation(R) {
  if (R == null || typeof R.length !== 'number' || R.length !== 9) {
    throw new TypeError('rotation must be a row-major 3x3 matrix of 9 numbers');
  }
  for (let i = 0; i < 9; i++) {
    if (!Number.isFinite(R[i])) throw new RangeError(`rotation entry ${i} is not finite (${R[i]})`);
  }
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) {
      let dot = 0;
      for (let k = 0; k < 3; k++) dot += R[i * 3 + k] * R[j * 3 + k];
      if (Math.abs(dot - (i === j ? 1 : 0)) > 1e-6) throw new RangeError('rotation matrix is not orthonormal');
    }
  }
  const det = R[0] * (R[4] * R[8] - R[5] * R[7]) - R[1] * (R[3] * R[8] - R[5] * R[6]) + R[2] * (R[3] * R[7] - R[4] * R[6]);
  if (det < 0) throw new RangeError('rotation matrix has determinant -1 (a reflection)');
}
