// Paper §V-C: close to a virtual speaker every Ambisonics channel but W is faded out, so walking
// through a speaker does not flip its direction abruptly. A cubic smoothstep is used because its
// slope is zero at both ends: the weight is C¹ in r and, since it is flat at r = 0, also C¹ in the
// listener position while passing through the speaker (r itself has a kink there).

/** Radius inside which the directional channels fade, m. */
export const NEAR_FIELD_RADIUS = 0.5;

/**
 * @param {number} r distance, m (>= 0)
 * @param {number} [radius] m, > 0
 * @returns {number} weight in [0, 1]: 0 at r = 0, 1 for r >= radius
 */
export function nearFieldWeight(r, radius = NEAR_FIELD_RADIUS) {
  if (!(r < radius)) return 1;
  if (!(r > 0)) return 0;
  const t = r / radius;
  return t * t * (3 - 2 * t);
}
