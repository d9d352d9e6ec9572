// Spherical t-designs for t = 1..21: point sets over which the mean of every spherical polynomial of
// degree <= t equals its mean over the sphere. Hardin & Sloane's designs, refined to rounding by
// tdesign-refine.js (the published copy in JSAmbisonics is rounded to 0.01 degree).

import data from './tdesigns.js';

/** @type {Map<number, Float64Array>} */
const cache = new Map();

/**
 * Unit vectors of the t-design of degree t (head frame: x front, y left, z up).
 * A fresh copy each call, so callers may modify it.
 * @param {number} t  integer 1..21
 * @returns {Float64Array}  3 per point: x0, y0, z0, x1, ...
 */
export function tDesign(t) {
  if (!Number.isInteger(t) || t < 1 || t > 21) {
    throw new RangeError(`t-designs exist here for t = 1..21, got ${String(t)}`);
  }
  let xyz = cache.get(t);
  if (!xyz) {
    xyz = Float64Array.from(/** @type {Record<string, number[]>} */ (data.designs)[String(t)]);
    cache.set(t, xyz);
  }
  return Float64Array.from(xyz);
}

/**
 * The same design as azimuth/elevation in radians.
 * @param {number} t
 * @returns {{azimuth: Float64Array, elevation: Float64Array}}
 */
export function tDesignDirections(t) {
  const xyz = tDesign(t);
  const L = xyz.length / 3;
  const azimuth = new Float64Array(L);
  const elevation = new Float64Array(L);
  for (let q = 0; q < L; q++) {
    const x = xyz[3 * q], y = xyz[3 * q + 1], z = xyz[3 * q + 2];
    azimuth[q] = Math.atan2(y, x);
    elevation[q] = Math.atan2(z, Math.hypot(x, y));
  }
  return { azimuth, elevation };
}
