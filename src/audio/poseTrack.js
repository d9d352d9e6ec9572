// A listener walk as timed poses (angles in degrees, as in files) turned into a pose at any time:
// linear interpolation between points, yaw the short way round (350 deg -> 10 deg turns +20, not
// -340), constant before the first and after the last point.

const DEG = Math.PI / 180;

/**
 * @typedef {{t:number, x:number, y:number, z?:number, yaw?:number, pitch?:number, roll?:number}} TimedPose
 *   t in s, metres, degrees
 */

/**
 * @param {TimedPose[]} points  sorted by t
 * @param {{z?:number, yaw?:number}} [defaults]  for points without z or yaw (degrees); pitch and roll default to 0
 * @returns {{duration:number, at:(t:number) => import('../acoustics/types.js').Pose}}
 */
export function poseTrack(points, defaults = {}) {
  if (!Array.isArray(points) || points.length === 0) {
    throw new TypeError('listener path must be a non-empty array of {t, x, y, z, yaw, pitch, roll}');
  }
  const zDefault = defaults.z ?? 1.6;
  const yawDefault = defaults.yaw ?? 90;
  const n = points.length;
  const t = new Float64Array(n);
  const rows = ['x', 'y', 'z', 'yaw', 'pitch', 'roll'].map(() => new Float64Array(n));
  points.forEach((p, i) => {
    if (!p || typeof p !== 'object') throw new TypeError(`listener path point ${i} must be an object`);
    const values = [p.t, p.x, p.y, p.z ?? zDefault, p.yaw ?? yawDefault, p.pitch ?? 0, p.roll ?? 0];
    ['t', 'x', 'y', 'z', 'yaw', 'pitch', 'roll'].forEach((key, k) => {
      const v = values[k];
      if (typeof v !== 'number' || !Number.isFinite(v)) {
        throw new RangeError(`listener path point ${i}: ${key} must be a finite number, got ${JSON.stringify(v)}`);
      }
    });
    if (i > 0 && !(p.t > t[i - 1])) {
      throw new RangeError(`listener path point ${i}: t = ${p.t} s must be later than the previous point's ${t[i - 1]} s`);
    }
    t[i] = p.t;
    for (let k = 0; k < 6; k++) rows[k][i] = values[k + 1];
  });
  // Unwrap yaw so that consecutive points differ by at most half a turn.
  const yaw = rows[3];
  for (let i = 1; i < n; i++) {
    let d = (yaw[i] - yaw[i - 1]) % 360;
    if (d > 180) d -= 360;
    if (d <= -180) d += 360;
    yaw[i] = yaw[i - 1] + d;
  }
  const at = (/** @type {number} */ time) => {
    let i = 0;
    let f = 0;
    if (!(time > t[0])) i = 0;
    else if (time >= t[n - 1]) i = n - 1;
    else {
      let lo = 0, hi = n - 1;
      while (hi - lo > 1) {
        const mid = (lo + hi) >> 1;
        if (t[mid] <= time) lo = mid; else hi = mid;
      }
      i = lo;
      f = (time - t[lo]) / (t[hi] - t[lo]);
    }
    const v = (/** @type {Float64Array} */ row) => (f > 0 ? row[i] + f * (row[i + 1] - row[i]) : row[i]);
    return { x: v(rows[0]), y: v(rows[1]), z: v(rows[2]), yaw: v(rows[3]) * DEG, pitch: v(rows[4]) * DEG, roll: v(rows[5]) * DEG };
  };
  return { duration: t[n - 1], at };
}
