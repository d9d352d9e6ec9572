// {x, y, z} helpers for code that runs once per plan. The per-frame loop in frame.js works on packed
// typed arrays instead.

/** @typedef {import('../scene/types.js').Vec3} Vec3 */

/** Degrees → radians: files and the UI speak degrees, the maths radians. */
export const DEG = Math.PI / 180;

/**
 * Unit vector of a world (or head) direction; azimuth counter-clockwise from +x, elevation up.
 * @param {number} azimuth rad
 * @param {number} elevation rad
 * @returns {Vec3}
 */
export function unitFromAngles(azimuth, elevation) {
  const ce = Math.cos(elevation);
  return { x: ce * Math.cos(azimuth), y: ce * Math.sin(azimuth), z: Math.sin(elevation) };
}

/**
 * @param {unknown} v
 * @returns {v is Vec3}
 */
export function isFiniteVec3(v) {
  const o = /** @type {any} */ (v);
  return o != null && Number.isFinite(o.x) && Number.isFinite(o.y) && Number.isFinite(o.z);
}
