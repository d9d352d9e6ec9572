// Equal temperament, A4 = 440 Hz = MIDI note 69.

/**
 * @param {number} midi  MIDI note number (fractional allowed)
 * @returns {number} Hz
 */
export function midiToHz(midi) {
  return 440 * 2 ** ((midi - 69) / 12);
}

const NAMES = { C: 0, D: 2, E: 4, F: 5, G: 7, A: 9, B: 11 };

/**
 * "A4", "C#3", "Bb1" to a MIDI note number.
 * @param {string} name
 * @returns {number}
 */
export function noteToMidi(name) {
  const m = /^([A-G])([#b]?)(-?\d)$/.exec(name);
  if (!m) throw new Error(`noteToMidi: "${name}" is not a note name like A4, C#3 or Bb1`);
  const accidental = m[2] === '#' ? 1 : m[2] === 'b' ? -1 : 0;
  return 12 * (Number(m[3]) + 1) + NAMES[m[1]] + accidental;
}
