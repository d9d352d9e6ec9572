// Organ-like additive pad: each note is a sum of harmonics with drawbar-style weights (more 2nd and
// 3rd than a flute, no noise) under a slow attack and release, held a whole bar, with a gentle
// tremolo so sustained chords are not static. Lowest register but the bass: F2–E4 (87–330 Hz).

import { addCircular, beatFrames, loopFrames } from './loop.js';
import { midiToHz, noteToMidi } from './pitch.js';
import { PROGRESSION } from './progression.js';

const HARMONICS = [[1, 1], [2, 0.8], [3, 0.55], [4, 0.35], [6, 0.22], [8, 0.15], [10, 0.08]];

/**
 * @param {number} freq  Hz
 * @param {number} hold  s at full level (then a 0.15 s release)
 * @param {number} fs
 * @param {import('./prng.js').Rng} rng  draws the harmonics' starting phases
 * @returns {Float64Array}
 */
export function organNote(freq, hold, fs, rng) {
  const attack = 0.06;
  const release = 0.15;
  const len = Math.round((hold + release) * fs);
  const y = new Float64Array(len);
  for (const [h, w] of HARMONICS) {
    const f = h * freq;
    if (f > 0.45 * fs) continue;
    const phase = rng.range(0, 2 * Math.PI);
    const dphi = 2 * Math.PI * f / fs;
    for (let i = 0; i < len; i++) y[i] += w * Math.sin(phase + dphi * i);
  }
  for (let i = 0; i < len; i++) {
    const t = i / fs;
    const env = t < attack ? t / attack : t < hold ? 1 : Math.max(0, 1 - (t - hold) / release);
    y[i] *= env * (1 + 0.12 * Math.sin(2 * Math.PI * 5.5 * t));
  }
  return y;
}

/**
 * "Organ": the progression's chords held a bar each.
 * @param {import('./loop.js').LoopSpec} spec
 * @param {import('./prng.js').Rng} rng
 * @returns {Float64Array}
 */
export function organLoop(spec, rng) {
  const out = new Float64Array(loopFrames(spec));
  const bar = beatFrames(spec) * spec.beatsPerBar;
  for (let b = 0; b < spec.bars; b++) {
    for (const tone of PROGRESSION[b % PROGRESSION.length].pad) {
      addCircular(out, organNote(midiToHz(noteToMidi(tone)), bar / spec.sampleRate, spec.sampleRate, rng), b * bar);
    }
  }
  return out;
}
