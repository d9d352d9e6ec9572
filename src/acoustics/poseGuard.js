// A head tracker or a UI bug can hand us NaN or ±Infinity. One bad value must not turn every gain
// of the graph into NaN (Web Audio then goes silent or throws), so poses are made finite first.

/** @typedef {import('./types.js').Pose} Pose */

/** Listener coordinates beyond ±100 km are clamped: past the 61 km a 179 s Web Audio delay line can
 * hold, so nothing audible changes, yet far enough that a listener inside any room the scene format
 * accepts in practice (the validator warns above 1 km; 10 km rooms are tested) is never moved. */
export const POSITION_LIMIT = 100_000;

const KEYS = /** @type {const} */ (['x', 'y', 'z', 'yaw', 'pitch', 'roll']);

/**
 * Copies `pose` into `out`, replacing every non-finite component by the same component of
 * `fallback` and clamping x, y, z to ±POSITION_LIMIT. Pass the previous finite pose as `fallback`
 * to get "hold the last finite value" behaviour.
 * @param {Partial<Pose>} pose
 * @param {Pose} fallback must itself be finite
 * @param {Pose} [out]
 * @returns {Pose}
 */
export function finitePose(pose, fallback, out = { x: 0, y: 0, z: 0, yaw: 0, pitch: 0, roll: 0 }) {
  const p = pose ?? {};
  for (const k of KEYS) {
    const v = p[k];
    out[k] = typeof v === 'number' && Number.isFinite(v) ? v : fallback[k];
  }
  out.x = clamp(out.x); out.y = clamp(out.y); out.z = clamp(out.z);
  return out;
}

/** @param {number} v */
function clamp(v) {
  return v > POSITION_LIMIT ? POSITION_LIMIT : v < -POSITION_LIMIT ? -POSITION_LIMIT : v;
}
