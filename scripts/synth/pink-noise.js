// Pink-ish noise by the Voss–McCartney method: rows of held random values, row k re-drawn every
// 2^k samples (picked by the trailing zeros of a counter), summed with a white row. Each row adds
// about an octave of 1/f slope, so R rows give roughly -3 dB/octave from fs/2^(R+1) up to fs/2.
// Noise is not periodic, so the loop is made seamless by a cross-fade (loop.js).

import { crossfadeLoop, loopFrames } from './loop.js';

const ROWS = 12;

/**
 * @param {number} frames
 * @param {import('./prng.js').Rng} rng
 * @returns {Float64Array}
 */
export function pinkNoise(frames, rng) {
  const rows = new Float64Array(ROWS);
  for (let k = 0; k < ROWS; k++) rows[k] = rng.range(-1, 1);
  let sum = rows.reduce((a, b) => a + b, 0);
  const y = new Float64Array(frames);
  for (let i = 0; i < frames; i++) {
    const counter = (i + 1) & ((1 << ROWS) - 1);
    if (counter !== 0) {
      const k = 31 - Math.clz32(counter & -counter); // trailing zeros
      const v = rng.range(-1, 1);
      sum += v - rows[k];
      rows[k] = v;
    }
    y[i] = (sum + rng.range(-1, 1)) / (ROWS + 1);
  }
  return y;
}

/**
 * "Noise": continuous pink-ish noise, cross-faded over 50 ms at the loop point.
 * @param {import('./loop.js').LoopSpec} spec
 * @param {import('./prng.js').Rng} rng
 * @returns {Float64Array}
 */
export function noiseLoop(spec, rng) {
  const fade = Math.round(0.05 * spec.sampleRate);
  return crossfadeLoop(pinkNoise(loopFrames(spec) + fade, rng), fade, 'equal-power');
}
