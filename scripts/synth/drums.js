// Drum kit: kick (a sine swept down from ~150 Hz), snare (a 185 Hz body plus band-limited noise)
// and hi-hat (differentiated noise: almost nothing below 5 kHz). The broadest spectrum of the
// demo sources, and the sharpest transients, which is what makes it easy to localise.

import { addCircular, beatFrames, loopFrames, percEnvelope } from './loop.js';

/**
 * @param {number} fs
 * @returns {Float64Array}
 */
export function kick(fs) {
  const len = Math.round(0.45 * fs);
  const y = new Float64Array(len);
  const sweep = 0.035; // s: pitch-drop time constant
  for (let i = 0; i < len; i++) {
    const t = i / fs;
    const phase = 2 * Math.PI * (45 * t + 105 * sweep * (1 - Math.exp(-t / sweep)));
    y[i] = Math.sin(phase) * percEnvelope(t, 0.002, 0.16);
  }
  return y;
}

/**
 * @param {number} fs
 * @param {import('./prng.js').Rng} rng
 * @returns {Float64Array}
 */
export function snare(fs, rng) {
  const len = Math.round(0.3 * fs);
  const y = new Float64Array(len);
  let lp = 0;
  let prev = 0;
  for (let i = 0; i < len; i++) {
    const t = i / fs;
    // Noise band-limited between a first difference (high-pass) and a one-pole low-pass.
    const w = rng.range(-1, 1);
    lp += 0.45 * (w - prev - lp);
    prev = w;
    y[i] = 0.45 * Math.sin(2 * Math.PI * 185 * t) * percEnvelope(t, 0.001, 0.05)
      + 0.9 * lp * percEnvelope(t, 0.001, 0.07);
  }
  return y;
}

/**
 * @param {number} fs
 * @param {import('./prng.js').Rng} rng
 * @param {number} decay  s (short for closed, longer for open)
 * @returns {Float64Array}
 */
export function hat(fs, rng, decay) {
  const len = Math.round(Math.min(0.4, 8 * decay) * fs);
  const y = new Float64Array(len);
  let w1 = 0;
  let w2 = 0;
  for (let i = 0; i < len; i++) {
    const w = rng.range(-1, 1);
    // Second difference: +12 dB/octave, so the energy sits in the top octaves.
    y[i] = 0.25 * (w - 2 * w1 + w2) * percEnvelope(i / fs, 0.0005, decay);
    w2 = w1; w1 = w;
  }
  return y;
}

/**
 * "Drums": kick on 1, 3 and the "and" of 3, snare on 2 and 4, eighth-note hats with an open hat at
 * the end of every bar and a snare pickup into the loop point.
 * @param {import('./loop.js').LoopSpec} spec
 * @param {import('./prng.js').Rng} rng
 * @returns {Float64Array}
 */
export function drumLoop(spec, rng) {
  const out = new Float64Array(loopFrames(spec));
  const beat = beatFrames(spec);
  const fs = spec.sampleRate;
  const kickSound = kick(fs);
  for (let bar = 0; bar < spec.bars; bar++) {
    const b0 = bar * spec.beatsPerBar;
    for (const at of [0, 2, 2.5]) addCircular(out, kickSound, (b0 + at) * beat, at === 2.5 ? 0.7 : 1);
    for (const at of [1, 3]) addCircular(out, snare(fs, rng), (b0 + at) * beat);
    for (let k = 0; k < 2 * spec.beatsPerBar; k++) {
      const open = k === 2 * spec.beatsPerBar - 1;
      addCircular(out, hat(fs, rng, open ? 0.09 : 0.025), (b0 + k / 2) * beat, k % 2 === 0 ? 1 : 0.6);
    }
  }
  const last = spec.bars * spec.beatsPerBar;
  for (const at of [last - 0.5, last - 0.25]) addCircular(out, snare(fs, rng), at * beat, 0.6);
  return out;
}
