// Head orientation per docs/conventions.md: R_head = Rz(yaw)·Ry(pitch)·Rx(roll), head frame x front,
// y left, z up. Positive pitch turns the nose DOWN because Ry rotates +x towards −z in a right-handed
// frame; a world vector v seen from the head is R_headᵀ·(v − p_listener).

/** @typedef {import('./types.js').Pose} Pose */
/** @typedef {import('../scene/types.js').Vec3} Vec3 */

/**
 * Row-major 3×3 head rotation; its columns are the head's front, left and up axes in world
 * coordinates.
 * @param {{yaw:number, pitch:number, roll:number}} pose radians
 * @param {Float64Array} [out] 9 entries, reused when given
 * @returns {Float64Array}
 */
export function headRotation(pose, out = new Float64Array(9)) {
  const cy = Math.cos(pose.yaw), sy = Math.sin(pose.yaw);
  const cp = Math.cos(pose.pitch), sp = Math.sin(pose.pitch);
  const cr = Math.cos(pose.roll), sr = Math.sin(pose.roll);
  // Rz·Ry·Rx multiplied out by hand, so the 60 Hz loop does no matrix products.
  out[0] = cy * cp; out[1] = cy * sp * sr - sy * cr; out[2] = cy * sp * cr + sy * sr;
  out[3] = sy * cp; out[4] = sy * sp * sr + cy * cr; out[5] = sy * sp * cr - cy * sr;
  out[6] = -sp;     out[7] = cp * sr;                out[8] = cp * cr;
  return out;
}

/**
 * Head-frame coordinates of a world point: R_headᵀ·(v − p_listener).
 * @param {Pose} pose
 * @param {Vec3} v world point, m
 * @returns {Vec3}
 */
export function toHead(pose, v) {
  const R = headRotation(pose);
  const dx = v.x - pose.x, dy = v.y - pose.y, dz = v.z - pose.z;
  return {
    x: R[0] * dx + R[3] * dy + R[6] * dz,
    y: R[1] * dx + R[4] * dy + R[7] * dz,
    z: R[2] * dx + R[5] * dy + R[8] * dz,
  };
}

/**
 * Head-relative azimuth (counter-clockwise from the nose, +π/2 = left) and elevation of a world
 * point. A point at the listener's own position has no direction and reports straight ahead (0, 0).
 * @param {Pose} pose
 * @param {Vec3} v
 * @returns {{azimuth:number, elevation:number}}
 */
export function headDirection(pose, v) {
  const h = toHead(pose, v);
  return { azimuth: Math.atan2(h.y, h.x), elevation: Math.atan2(h.z, Math.hypot(h.x, h.y)) };
}
