// Paper eq. (5): γ = 1 omni, 0.5 cardioid, 0 figure of eight. For γ < 0.5 the rear lobe is negative:
// that is the polarity inversion of a real figure-of-eight and is kept on purpose.

/**
 * @param {number} gamma directivity, [0, 1]
 * @param {number} cosPhi cosine of the angle between the speaker's facing direction and the
 *   direction from the speaker to the listener
 * @returns {number}
 */
export function directivityGain(gamma, cosPhi) {
  return gamma + (1 - gamma) * cosPhi;
}
