// Paper eq. (6). Both branches equal 1 at r = 1, so the law is continuous for every α and g0; below
// 1 m it interpolates linearly to g0 at the source (arrays use a small g0 so that one capsule does
// not dominate when the listener walks through it, paper Fig. 3).

/**
 * @param {number} r  distance, m (>= 0)
 * @param {number} alpha exponent of the far law, > 0
 * @param {number} g0 gain at r = 0, >= 0
 * @returns {number}
 */
export function distanceGain(r, alpha, g0) {
  return r <= 1 ? g0 + (1 - g0) * r : Math.pow(r, -alpha);
}
