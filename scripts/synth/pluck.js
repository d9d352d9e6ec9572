// Plucked string by Karplus–Strong: a noise burst circulating in a delay loop of one period whose
// two-point average is the string's frequency-dependent loss. The average adds half a sample of
// delay and a first-order all-pass supplies the fractional rest, so the pitch is exact rather than
// rounded to fs/integer (which would put high notes audibly out of tune).

import { addCircular, beatFrames, loopFrames } from './loop.js';
import { midiToHz, noteToMidi } from './pitch.js';
import { PROGRESSION } from './progression.js';

/**
 * @param {number} freq     Hz
 * @param {number} seconds  note length (the last 20 ms fade out)
 * @param {number} fs       Hz
 * @param {import('./prng.js').Rng} rng
 * @param {{t60?: number, brightness?: number}} [options]  t60: decay to -60 dB (s); brightness in (0, 1]
 * @returns {Float64Array}
 */
export function pluckNote(freq, seconds, fs, rng, { t60 = 1.5, brightness = 0.4 } = {}) {
  const period = fs / freq;
  const n = Math.floor(period - 0.6); // leaves an all-pass delay d in [0.1, 1.1)
  if (n < 2) throw new Error(`pluckNote: ${freq} Hz is too high for ${fs} Hz`);
  const d = period - 0.5 - n;
  const ap = (1 - d) / (1 + d);
  const loss = 10 ** (-3 / (t60 * freq));
  const len = Math.round(seconds * fs);
  const y = new Float64Array(len);

  // Excitation: one period of white noise, softened by a one-pole low-pass (a softer pick).
  const burst = new Float64Array(n);
  let lp = 0;
  for (let i = 0; i < n; i++) { lp += brightness * (rng.range(-1, 1) - lp); burst[i] = lp; }
  // The loop passes DC almost unattenuated, so any mean left in the burst would linger as an offset.
  const mean = burst.reduce((a, b) => a + b, 0) / n;
  for (let i = 0; i < n; i++) burst[i] -= mean;

  let apIn1 = 0;
  let apOut1 = 0;
  for (let i = 0; i < len; i++) {
    const avg = i > n ? 0.5 * (y[i - n] + y[i - n - 1]) : i === n ? 0.5 * y[0] : 0;
    const apOut = ap * avg + apIn1 - ap * apOut1;
    apIn1 = avg; apOut1 = apOut;
    y[i] = (i < n ? burst[i] : 0) + loss * apOut;
  }
  const fade = Math.min(len, Math.round(0.02 * fs));
  for (let i = 0; i < fade; i++) y[len - 1 - i] *= i / fade;
  return y;
}

/**
 * "Guitar": eighth-note arpeggios over the progression, F3–C5 (175–523 Hz).
 * @param {import('./loop.js').LoopSpec} spec
 * @param {import('./prng.js').Rng} rng
 * @returns {Float64Array}
 */
export function guitarLoop(spec, rng) {
  const out = new Float64Array(loopFrames(spec));
  const eighth = beatFrames(spec) / 2;
  const order = [0, 1, 2, 3, 2, 1, 2, 3];
  for (let bar = 0; bar < spec.bars; bar++) {
    const tones = PROGRESSION[bar % PROGRESSION.length].arp;
    for (let k = 0; k < spec.beatsPerBar * 2; k++) {
      const f = midiToHz(noteToMidi(tones[order[k % order.length]]));
      const accent = k % 2 === 0 ? 1 : 0.75;
      const start = (bar * spec.beatsPerBar * 2 + k) * eighth;
      addCircular(out, pluckNote(f, 1.2, spec.sampleRate, rng), start, accent);
    }
  }
  return out;
}
