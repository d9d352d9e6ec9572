// Flute-like lead: a nearly pure tone (weak 2nd and 3rd harmonics) with delayed vibrato and a
// little breath noise. The highest melodic part, C5–C6 (523–1047 Hz), a single line.

import { addCircular, beatFrames, loopFrames } from './loop.js';
import { midiToHz, noteToMidi } from './pitch.js';

/**
 * @param {number} freq     Hz
 * @param {number} seconds
 * @param {number} fs
 * @param {import('./prng.js').Rng} rng
 * @returns {Float64Array}
 */
export function fluteNote(freq, seconds, fs, rng) {
  const len = Math.round(seconds * fs);
  const y = new Float64Array(len);
  const attack = 0.05;
  const release = 0.08;
  let phase = 0;
  let breath = 0;
  for (let i = 0; i < len; i++) {
    const t = i / fs;
    // Vibrato fades in after the attack, +-0.5 % at 5 Hz, as a player's would.
    const depth = 0.005 * Math.min(1, Math.max(0, (t - 0.15) / 0.2));
    phase += 2 * Math.PI * freq * (1 + depth * Math.sin(2 * Math.PI * 5 * t)) / fs;
    breath += 0.3 * (rng.range(-1, 1) - breath);
    const env = Math.min(1, t / attack, Math.max(0, (seconds - t) / release));
    y[i] = env * (Math.sin(phase) + 0.2 * Math.sin(2 * phase) + 0.08 * Math.sin(3 * phase) + 0.06 * breath);
  }
  return y;
}

// [note, start beat, length in beats] over the 4-bar progression (Am F C G).
/** @type {[string, number, number][]} */
const MELODY = [
  ['E5', 0, 1], ['A5', 1, 1], ['G5', 2, 1.5], ['E5', 3.5, 0.5],
  ['F5', 4, 1.5], ['A5', 5.5, 0.5], ['C6', 6, 2],
  ['G5', 8, 1], ['E5', 9, 1], ['C5', 10, 1], ['E5', 11, 1],
  ['D5', 12, 1.5], ['B5', 13.5, 0.5], ['G5', 14, 1], ['D5', 15, 1],
];

/**
 * "Flute": the melody above. Written for 4 bars of 4/4; other lengths repeat or cut it.
 * @param {import('./loop.js').LoopSpec} spec
 * @param {import('./prng.js').Rng} rng
 * @returns {Float64Array}
 */
export function fluteLoop(spec, rng) {
  const out = new Float64Array(loopFrames(spec));
  const beat = beatFrames(spec);
  const beats = spec.bars * spec.beatsPerBar;
  for (let rep = 0; rep * 16 < beats; rep++) {
    for (const [note, at, len] of MELODY) {
      if (rep * 16 + at >= beats) continue;
      const seconds = len * beat / spec.sampleRate * 0.95; // slightly detached
      addCircular(out, fluteNote(midiToHz(noteToMidi(note)), seconds, spec.sampleRate, rng), (rep * 16 + at) * beat);
    }
  }
  return out;
}
