// Bass: a band-limited sawtooth whose upper harmonics die away faster than the fundamental, the
// way a plucked synth bass's filter closes. Built from harmonics so nothing aliases.
// Register F1–C3 (44–131 Hz), below every other part.

import { addCircular, beatFrames, loopFrames } from './loop.js';
import { midiToHz, noteToMidi } from './pitch.js';
import { PROGRESSION } from './progression.js';

/**
 * @param {number} freq     Hz
 * @param {number} seconds
 * @param {number} fs
 * @returns {Float64Array}
 */
export function bassNote(freq, seconds, fs) {
  const len = Math.round(seconds * fs);
  const y = new Float64Array(len);
  const topHz = Math.min(2500, 0.45 * fs);
  for (let h = 1; h * freq < topHz; h++) {
    const dphi = 2 * Math.PI * h * freq / fs;
    const tau = 0.6 / (1 + 0.5 * h); // s: higher harmonics fade first
    const step = Math.exp(-1 / (fs * tau));
    let a = 1 / h;
    for (let i = 0; i < len; i++) { y[i] += a * Math.sin(dphi * i); a *= step; }
  }
  const attack = Math.round(0.004 * fs);
  const release = Math.round(0.03 * fs);
  for (let i = 0; i < Math.min(attack, len); i++) y[i] *= i / attack;
  for (let i = 0; i < Math.min(release, len); i++) y[len - 1 - i] *= i / release;
  return y;
}

// [beat, chord tone index (0 root, 1 fifth, 2 octave), length in beats]
const PATTERN = [[0, 0, 0.9], [1, 0, 0.4], [1.5, 2, 0.4], [2, 1, 0.9], [3, 0, 0.4], [3.5, 2, 0.4]];

/**
 * "Bass": root, fifth and octave of each bar's chord.
 * @param {import('./loop.js').LoopSpec} spec
 * @returns {Float64Array}
 */
export function bassLoop(spec) {
  const out = new Float64Array(loopFrames(spec));
  const beat = beatFrames(spec);
  const secondsPerBeat = beat / spec.sampleRate;
  for (let bar = 0; bar < spec.bars; bar++) {
    const tones = PROGRESSION[bar % PROGRESSION.length].bass;
    for (const [at, tone, beats] of PATTERN) {
      const note = bassNote(midiToHz(noteToMidi(tones[tone])), beats * secondsPerBeat, spec.sampleRate);
      addCircular(out, note, (bar * spec.beatsPerBar + at) * beat);
    }
  }
  return out;
}
