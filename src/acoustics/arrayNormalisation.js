// Paper §III: each four-channel array samples the sound field at one point, so several arrays close
// together must not add up to a louder field than one array would give. Array i's gain is scaled by
//   w_i = 1 / sqrt( Σ_j K(|c_i − c_j|) ),   K(d) = ½(1 + cos(π d / R)) for d < R, else 0,
// over all array centres c_j (j = i included, K(0) = 1). n coincident arrays thus get 1/√n each
// and their incoherent powers sum to one array's power; an array with no neighbour within R keeps
// gain 1. K is continuous with zero slope at d = 0 and d = R, so gains change smoothly when arrays
// move. Mono objects are sources, not samples of a field, and are never normalised.

/** @typedef {import('../scene/types.js').Vec3} Vec3 */

/** Radius beyond which two arrays no longer share intensity, m. */
export const NORMALISATION_RADIUS = 2;

/**
 * Overlap kernel K(d).
 * @param {number} d distance between array centres, m
 * @param {number} [radius] m, > 0
 * @returns {number} in [0, 1]
 */
export function overlapKernel(d, radius = NORMALISATION_RADIUS) {
  if (!(d < radius)) return 0;
  return 0.5 * (1 + Math.cos((Math.PI * d) / radius));
}

/**
 * Intensity-normalisation factors w_i for a set of array centres.
 * @param {Vec3[]} centres
 * @param {number} [radius] m, > 0
 * @returns {number[]} one factor per centre, in (0, 1]
 */
export function arrayNormalisation(centres, radius = NORMALISATION_RADIUS) {
  if (!Array.isArray(centres)) throw new TypeError('arrayNormalisation: centres must be an array');
  if (!(radius > 0) || !Number.isFinite(radius)) {
    throw new RangeError(`arrayNormalisation: radius must be a positive number of metres, got ${radius}`);
  }
  return centres.map((ci) => {
    let sum = 0;
    for (const cj of centres) sum += overlapKernel(Math.hypot(ci.x - cj.x, ci.y - cj.y, ci.z - cj.z), radius);
    return 1 / Math.sqrt(sum);
  });
}
