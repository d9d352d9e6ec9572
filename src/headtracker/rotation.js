// 3x3 rotation matrices (row-major Float64Array(9)) and unit quaternions [w, x, y, z].
// A matrix R maps head-frame coordinates to reference-frame coordinates (v_ref = R v_head);
// a quaternion q does the same through v_ref = q v_head q*. Kept local to the head tracker so
// this module has no dependency on the engine's math while the engine is being written.

/** @typedef {Float64Array} Mat3 row-major 3x3 */
/** @typedef {[number, number, number, number]} Quat [w, x, y, z] */

/** @returns {Mat3} */
export function identity() {
  return new Float64Array([1, 0, 0, 0, 1, 0, 0, 0, 1]);
}

/**
 * @param {ArrayLike<number>} a
 * @param {ArrayLike<number>} b
 * @returns {Mat3} a·b
 */
export function multiply(a, b) {
  const out = new Float64Array(9);
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) {
      out[3 * i + j] = a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j];
    }
  }
  return out;
}

/**
 * The inverse of a rotation.
 * @param {ArrayLike<number>} m
 * @returns {Mat3}
 */
export function transpose(m) {
  return new Float64Array([m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]]);
}

/**
 * @param {ArrayLike<number>} m
 * @param {ArrayLike<number>} v
 * @returns {[number, number, number]} m·v
 */
export function apply(m, v) {
  return [
    m[0] * v[0] + m[1] * v[1] + m[2] * v[2],
    m[3] * v[0] + m[4] * v[1] + m[5] * v[2],
    m[6] * v[0] + m[7] * v[1] + m[8] * v[2],
  ];
}

/** @param {number} a rad @returns {Mat3} right-handed rotation about z */
export function rotZ(a) {
  const c = Math.cos(a), s = Math.sin(a);
  return new Float64Array([c, -s, 0, s, c, 0, 0, 0, 1]);
}

/** @param {number} a rad @returns {Mat3} right-handed rotation about y (positive = nose down, y left) */
export function rotY(a) {
  const c = Math.cos(a), s = Math.sin(a);
  return new Float64Array([c, 0, s, 0, 1, 0, -s, 0, c]);
}

/** @param {number} a rad @returns {Mat3} right-handed rotation about x */
export function rotX(a) {
  const c = Math.cos(a), s = Math.sin(a);
  return new Float64Array([1, 0, 0, 0, c, -s, 0, s, c]);
}

/**
 * R = Rz(yaw)·Ry(pitch)·Rx(roll): the intrinsic z-y'-x'' convention of docs/conventions.md.
 * @param {number} yaw rad
 * @param {number} pitch rad, positive = nose down
 * @param {number} roll rad
 * @returns {Mat3}
 */
export function fromYawPitchRoll(yaw, pitch, roll) {
  return multiply(multiply(rotZ(yaw), rotY(pitch)), rotX(roll));
}

/**
 * Rotation matrix of a quaternion, normalised first so a slightly off-unit input (14-bit
 * quantisation) still gives an orthogonal matrix. Returns null for a (near-)zero quaternion,
 * which has no direction to normalise to.
 * @param {ArrayLike<number>} q [w, x, y, z]
 * @returns {Mat3 | null}
 */
export function quaternionToMatrix(q) {
  const n = Math.hypot(q[0], q[1], q[2], q[3]);
  if (!(n > 1e-9)) return null;
  const w = q[0] / n, x = q[1] / n, y = q[2] / n, z = q[3] / n;
  return new Float64Array([
    1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
    2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
    2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y),
  ]);
}

/**
 * Unit quaternion of a rotation matrix (Shepperd: pivot on the largest of w, x, y, z so the
 * square root never sees a value near zero). Returned with w >= 0.
 * @param {ArrayLike<number>} m
 * @returns {Quat}
 */
export function matrixToQuaternion(m) {
  const tr = m[0] + m[4] + m[8];
  let w, x, y, z;
  if (tr >= m[0] && tr >= m[4] && tr >= m[8]) {
    const s = 2 * Math.sqrt(Math.max(1 + tr, 0));
    w = s / 4; x = (m[7] - m[5]) / s; y = (m[2] - m[6]) / s; z = (m[3] - m[1]) / s;
  } else if (m[0] >= m[4] && m[0] >= m[8]) {
    const s = 2 * Math.sqrt(Math.max(1 + m[0] - m[4] - m[8], 0));
    x = s / 4; w = (m[7] - m[5]) / s; y = (m[1] + m[3]) / s; z = (m[2] + m[6]) / s;
  } else if (m[4] >= m[8]) {
    const s = 2 * Math.sqrt(Math.max(1 - m[0] + m[4] - m[8], 0));
    y = s / 4; w = (m[2] - m[6]) / s; x = (m[1] + m[3]) / s; z = (m[5] + m[7]) / s;
  } else {
    const s = 2 * Math.sqrt(Math.max(1 - m[0] - m[4] + m[8], 0));
    z = s / 4; w = (m[3] - m[1]) / s; x = (m[2] + m[6]) / s; y = (m[5] + m[7]) / s;
  }
  const n = Math.hypot(w, x, y, z);
  const sign = w < 0 ? -1 : 1;
  return [sign * w / n, sign * x / n, sign * y / n, sign * z / n];
}

/**
 * Spherical interpolation from a to b by t along the shorter arc: q and -q are the same rotation,
 * so b is negated when it lies in the other hemisphere (otherwise a 350° turn would be taken
 * instead of a 10° one).
 * @param {ArrayLike<number>} a unit
 * @param {ArrayLike<number>} b unit
 * @param {number} t in [0, 1]
 * @returns {Quat}
 */
export function slerp(a, b, t) {
  let d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  const s = d < 0 ? -1 : 1;
  d = Math.min(1, Math.abs(d));
  const theta = Math.acos(d);
  let wa, wb;
  if (theta < 1e-6) {
    // sin θ → 0: the linear blend is exact to O(θ²) and avoids 0/0.
    wa = 1 - t; wb = t;
  } else {
    const sn = Math.sin(theta);
    wa = Math.sin((1 - t) * theta) / sn;
    wb = Math.sin(t * theta) / sn;
  }
  const out = /** @type {Quat} */ ([0, 1, 2, 3].map((i) => wa * a[i] + wb * s * b[i]));
  const n = Math.hypot(out[0], out[1], out[2], out[3]);
  return [out[0] / n, out[1] / n, out[2] / n, out[3] / n];
}

/**
 * Angle (rad, in [0, π]) of the rotation taking a to b, the same for b and -b.
 * atan2 rather than acos: acos loses half the digits near 0, where jitter lives.
 * @param {ArrayLike<number>} a unit
 * @param {ArrayLike<number>} b unit
 * @returns {number}
 */
export function angleBetween(a, b) {
  // Components of a* b.
  const w = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  const x = a[0] * b[1] - a[1] * b[0] - a[2] * b[3] + a[3] * b[2];
  const y = a[0] * b[2] + a[1] * b[3] - a[2] * b[0] - a[3] * b[1];
  const z = a[0] * b[3] - a[1] * b[2] + a[2] * b[1] - a[3] * b[0];
  return 2 * Math.atan2(Math.hypot(x, y, z), Math.abs(w));
}

/**
 * True when m is a finite proper rotation (orthonormal, det +1) to within tol.
 * @param {ArrayLike<number>} m
 * @param {number} [tol]
 * @returns {boolean}
 */
export function isRotation(m, tol = 1e-6) {
  if (!m || m.length !== 9) return false;
  for (let i = 0; i < 9; i++) if (!Number.isFinite(m[i])) return false;
  const p = multiply(m, transpose(m));
  for (let i = 0; i < 9; i++) if (Math.abs(p[i] - (i % 4 === 0 ? 1 : 0)) > tol) return false;
  const det = m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6])
    + m[2] * (m[3] * m[7] - m[4] * m[6]);
  return Math.abs(det - 1) <= tol;
}
