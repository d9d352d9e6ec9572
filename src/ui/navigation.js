// Pure pose updates for walking and turning, so the page and the tests share one rule set.

const TAU = 2 * Math.PI;

/** Walking speed for the arrow keys (m/s): a brisk indoor walk. */
export const WALK_SPEED = 1.4;
/** Turning rate for the arrow keys (rad/s). */
export const TURN_RATE = Math.PI / 2;
/** Keep the head this far from the walls (m) so it never sits exactly on a wall. */
export const WALL_MARGIN = 0.05;

/** @typedef {import('../acoustics/types.js').Pose} Pose */

/**
 * Wraps an angle into (-pi, pi].
 * @param {number} a rad
 */
export function wrapAngle(a) {
  let w = ((a + Math.PI) % TAU + TAU) % TAU - Math.PI;
  if (w === -Math.PI) w = Math.PI;
  return w;
}

/**
 * Keeps a point inside the room (with a small margin) unless leaving is allowed; always finite.
 * @param {Pose} pose
 * @param {{width:number, length:number, height:number}} room
 * @param {boolean} allowOutside
 * @returns {Pose}
 */
export function constrainPose(pose, room, allowOutside) {
  const finite = (v, d) => (Number.isFinite(v) ? v : d);
  let x = finite(pose.x, room.width / 2);
  let y = finite(pose.y, room.length / 2);
  let z = finite(pose.z, Math.min(1.6, room.height / 2));
  if (!allowOutside) {
    const clamp = (v, lo, hi) => (lo > hi ? (lo + hi) / 2 : Math.min(hi, Math.max(lo, v)));
    x = clamp(x, WALL_MARGIN, room.width - WALL_MARGIN);
    y = clamp(y, WALL_MARGIN, room.length - WALL_MARGIN);
    z = clamp(z, WALL_MARGIN, room.height - WALL_MARGIN);
  }
  return {
    x, y, z,
    yaw: wrapAngle(finite(pose.yaw, Math.PI / 2)),
    pitch: Math.max(-Math.PI / 2, Math.min(Math.PI / 2, finite(pose.pitch, 0))),
    roll: wrapAngle(finite(pose.roll, 0)),
  };
}

/**
 * Advances the pose for held arrow keys over dt seconds.
 * @param {Pose} pose
 * @param {{forward:number, turn:number}} keys forward: +1 up arrow, -1 down; turn: +1 left (CCW), -1 right
 * @param {number} dt s
 * @returns {Pose}
 */
export function stepPose(pose, keys, dt) {
  const yaw = pose.yaw + keys.turn * TURN_RATE * dt;
  const d = keys.forward * WALK_SPEED * dt;
  return { ...pose, yaw, x: pose.x + d * Math.cos(yaw), y: pose.y + d * Math.sin(yaw) };
}
