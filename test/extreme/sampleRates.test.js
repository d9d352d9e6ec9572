import { describe, it, expect } from 'vitest';
import { render, mono, energy, sum, outputBound, outputPeak, clickAt } from './helpers/kit.js';

// Decoder filters designed at the HRIR rate are resampled to the context rate
// (src/audio/decoderBuffers.js). Whatever the pair, a source at head azimuth +90° must stay louder
// in the left ear, and the DC gain of the chain must not depend on the rate: the W filter's
// DC sum is the HRIR set's DC gain, which resampling (each polyphase branch sums to 1) keeps.
const L = { x: 5, y: 5, z: 1.6 };

describe('context rates 22.05 / 44.1 / 48 / 96 kHz against 44.1 and 48 kHz HRIR sets', () => {
  for (const hrirRate of [44100, 48000]) {
    for (const rate of [22050, 44100, 48000, 96000]) {
      it(`HRIRs at ${hrirRate} Hz, context at ${rate} Hz`, async () => {
        const run = (x) => render({
          objects: [mono({ position: { x, y: 5, z: 1.6 } })], settings: { type: '3D', order: 2 }, rate, hrirRate,
          signal: clickAt(Math.round(0.005 * rate)), poses: [{ t: 0, ...L, yaw: 90 }], duration: 0.04,
        });
        const left = await run(3);
        const right = await run(7);
        expect(left.left.length).toBe(Math.ceil(0.04 * rate));
        const p = outputPeak(left);
        expect(p).toBeGreaterThan(0);
        expect(p).toBeLessThanOrEqual(outputBound(left.plan, left.decoder, { rate }));
        expect(energy(left.left)).toBeGreaterThan(2 * energy(left.right));
        expect(energy(right.right)).toBeGreaterThan(2 * energy(right.left));
        // DC level (sample sum): the same source rendered at the HRIR rate, where nothing is
        // resampled, is the reference. A filter's DC gain is the sum of its taps, so a resampler
        // that kept tap values would scale it by rate/hrirRate (+6 dB at 96 kHz from 48 kHz).
        const dc = (o) => sum(o.left) + sum(o.right);
        const ref = await render({
          objects: [mono({ position: { x: 3, y: 5, z: 1.6 } })], settings: { type: '3D', order: 2 }, rate: hrirRate, hrirRate,
          signal: clickAt(240), poses: [{ t: 0, ...L, yaw: 90 }], duration: 0.04,
        });
        // Within 0.25 dB: the resampled filter starts at t = 0, which cuts the kernel's pre-ringing
        // before the test head's tap at 48-kHz sample 8 (up to 2.5 % of the DC sum at 22.05 kHz).
        expect(Math.abs(20 * Math.log10(dc(left) / dc(ref)))).toBeLessThan(0.25);
      });
    }
  }
});
