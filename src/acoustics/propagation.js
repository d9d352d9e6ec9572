// Paper eq. (7): the delay line follows the path length, which also produces the Doppler shift.

/** Speed of sound, m/s (paper eq. 7). */
export const SPEED_OF_SOUND = 343;

/**
 * @param {number} r path length, m
 * @returns {number} s
 */
export function propagationDelay(r) {
  return r / SPEED_OF_SOUND;
}
