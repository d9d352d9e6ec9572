// What we do to a tracker's rotation before the engine sees it: undo an inverted device, flip
// axes whose sign a device gets wrong, recentre, and compose with the listener's UI heading.
// Matrices are row-major Float64Array(9) mapping head-frame vectors to the reference frame.

import { fromYawPitchRoll, multiply, rotY, rotZ, transpose } from './rotation.js';

/**
 * @typedef {object} DeviceCorrection
 * @property {boolean} [invert]     the device sends the scene rotation R_headᵀ (its switch): undo it
 * @property {boolean} [flipYaw]    negate yaw
 * @property {boolean} [flipPitch]  negate pitch
 * @property {boolean} [flipRoll]   negate roll
 */

/** @typedef {{yaw:number, pitch:number, roll:number}} YawPitchRoll radians, pitch positive = nose down */

// Below this cos(pitch) the yaw and roll axes coincide (gimbal lock) and only their combination
// is defined; 1e-7 keeps atan2 of the ordinary branch accurate to ~1e-9 rad up to the switch.
const GIMBAL_COS = 1e-7;

/**
 * Angles of R = Rz(yaw)·Ry(pitch)·Rx(roll), yaw and roll in (−π, π], pitch in [−π/2, π/2].
 * At pitch ±90° the split between yaw and roll is arbitrary: roll is set to 0 and yaw carries
 * the whole heading, so a display (or a 2D decoder using yaw only) still turns with the head.
 * @param {ArrayLike<number>} R
 * @returns {YawPitchRoll}
 */
export function yawPitchRoll(R) {
  // Clamp: rounding can push |R20| a hair above 1, and asin would answer NaN.
  const s = Math.max(-1, Math.min(1, -R[6]));
  const pitch = Math.asin(s);
  if (Math.hypot(R[0], R[3]) > GIMBAL_COS) {
    return { yaw: Math.atan2(R[3], R[0]), pitch, roll: Math.atan2(R[7], R[8]) };
  }
  // R = Rz(y)Ry(±π/2)Rx(r) has R01 = −sin(y ∓ r), R11 = cos(y ∓ r): with r = 0 that is y.
  return { yaw: Math.atan2(-R[1], R[4]), pitch: s > 0 ? Math.PI / 2 : -Math.PI / 2, roll: 0 };
}

/**
 * The heading alone (what 2D and mixed Ambisonics rotate by).
 * @param {ArrayLike<number>} R
 * @returns {number} rad
 */
export function yawOf(R) {
  return yawPitchRoll(R).yaw;
}

/**
 * Applies the device corrections. Flips act on the yaw/pitch/roll angles the user sees, so they
 * go through the angles; near pitch ±90° a yaw-only or roll-only flip is therefore ill-defined
 * (see yawPitchRoll). Invert is exact: the transpose.
 * @param {ArrayLike<number>} R
 * @param {DeviceCorrection} [c]
 * @returns {Float64Array}
 */
export function correctDevice(R, c = {}) {
  let out = c.invert ? transpose(R) : Float64Array.from(R);
  if (c.flipYaw || c.flipPitch || c.flipRoll) {
    const a = yawPitchRoll(out);
    out = fromYawPitchRoll(c.flipYaw ? -a.yaw : a.yaw, c.flipPitch ? -a.pitch : a.pitch, c.flipRoll ? -a.roll : a.roll);
  }
  return out;
}

/**
 * The reference that makes R "straight ahead". 'yaw' (default) keeps pitch and roll absolute,
 * so a listener recentring with a tilted head stays tilted; 'full' zeroes everything.
 * @param {ArrayLike<number>} R
 * @param {'yaw'|'full'} [mode]
 * @returns {Float64Array} R_ref
 */
export function recentreReference(R, mode = 'yaw') {
  if (mode === 'full') return Float64Array.from(R);
  if (mode !== 'yaw') throw new RangeError(`recentre mode must be 'yaw' or 'full', got ${JSON.stringify(mode)}`);
  return rotZ(yawOf(R));
}

/**
 * R_rel = R_ref⁻¹·R: the rotation relative to the recentred front.
 * @param {ArrayLike<number>} R
 * @param {ArrayLike<number>} ref
 * @returns {Float64Array}
 */
export function relativeTo(R, ref) {
  return multiply(transpose(ref), R);
}

/**
 * Final head orientation: the canvas heading and UI elevation first, the tracker on top, so
 * turning the head is relative to where the listener faces in the room.
 * R_head = Rz(uiYaw)·Ry(uiPitch)·R_tracker.
 * @param {number} uiYaw rad, world azimuth of the view direction
 * @param {number} uiPitch rad, positive = nose down (convert a UI's "up" once, before this)
 * @param {ArrayLike<number>} trackerR
 * @returns {Float64Array}
 */
export function composeWithUi(uiYaw, uiPitch, trackerR) {
  if (!Number.isFinite(uiYaw) || !Number.isFinite(uiPitch)) {
    throw new RangeError(`UI yaw and pitch must be finite radians, got ${uiYaw}, ${uiPitch}`);
  }
  return multiply(multiply(rotZ(uiYaw), rotY(uiPitch)), trackerR);
}
