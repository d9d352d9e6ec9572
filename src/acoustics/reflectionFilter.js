// Wall absorption grows with frequency (typical plaster, wood and glass absorb a few percent at
// 125 Hz and 10–30 % above 4 kHz), so every reflection darkens the sound. One low-pass per image
// path (a BiquadFilterNode in the engine) stands in for that: the cut-off halves with each
// reflection, 8 kHz after one wall and 4 kHz after two, so second-order images sound duller than
// first-order ones, as a cascade of two walls would.

/** Cut-off of the reflection low-pass by reflection order, Hz; null = no filter (direct sound). */
export const REFLECTION_LOWPASS_HZ = Object.freeze([null, 8000, 4000]);

/**
 * @param {number} order reflection order 0..2
 * @returns {number|null} Hz, or null for the direct path
 */
export function reflectionLowpassHz(order) {
  if (!Number.isInteger(order) || order < 0 || order >= REFLECTION_LOWPASS_HZ.length) {
    throw new RangeError(`reflectionLowpassHz: order must be 0, 1 or 2, got ${order}`);
  }
  return REFLECTION_LOWPASS_HZ[order];
}
