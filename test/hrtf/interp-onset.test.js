import { describe, it, expect } from 'vitest';
import { onsetTime, addShifted } from '../../src/hrtf/decoder/onset.js';

/** Gaussian pulse of width 3 samples at `at`: smooth enough to be band-limited to ~0.3 x Nyquist. */
const gauss = (t, at) => Math.exp(-0.5 * ((t - at) / 3) ** 2);

describe('onset times', () => {
  it('finds the -12 dB crossing of an impulse and of a ramp', () => {
    const h = new Float64Array(32);
    h[10] = -2; // sign does not matter
    expect(onsetTime(h)).toBeCloseTo(9.25, 12); // 0 -> 1 linear between 9 and 10 crosses 0.25 at 9.25
    const ramp = Float64Array.from({ length: 20 }, (_, t) => Math.max(0, t - 4)); // peak 15, 1/4 = 3.75 at t = 7.75
    expect(onsetTime(ramp)).toBeCloseTo(7.75, 12);
    expect(onsetTime(new Float64Array(8))).toBe(0);
  });

  it('reads a slice of a longer array', () => {
    const h = new Float64Array(40);
    h[25] = 1;
    expect(onsetTime(h, 20, 20)).toBeCloseTo(4.25, 12);
  });
});

describe('fractional shifts', () => {
  it('shifts by whole samples exactly', () => {
    const x = Float64Array.from({ length: 16 }, (_, t) => t + 1);
    const out = new Float64Array(16);
    addShifted(x, 0, 16, 3, 2, out);
    for (let t = 0; t < 16; t++) expect(out[t]).toBe(t < 3 ? 0 : 2 * (t - 2));
    const back = new Float64Array(16);
    addShifted(x, 0, 16, -2, 1, back);
    for (let t = 0; t < 14; t++) expect(back[t]).toBe(t + 3);
  });

  it('delays a band-limited pulse by a fraction of a sample', () => {
    for (const shift of [0.3, 2.5, -1.7, 4.91]) {
      const x = Float64Array.from({ length: 64 }, (_, t) => gauss(t, 30));
      const out = new Float64Array(64);
      addShifted(x, 0, 64, shift, 1, out);
      for (let t = 10; t < 54; t++) expect(out[t]).toBeCloseTo(gauss(t, 30 + shift), 3);
    }
  });
});
