import { describe, it, expect } from 'vitest';
import { addDelayedCircular, sincTaps } from '../../scripts/synth/fractional-delay.js';

describe('windowed-sinc fractional delay', () => {
  it('taps sum to 1 and an integer delay is an exact circular shift', () => {
    const taps = sincTaps(0.37, 24, 8);
    expect(taps.reduce((a, b) => a + b, 0)).toBeCloseTo(1, 14);
    const x = Float64Array.from({ length: 100 }, (_, i) => Math.sin(i * 0.7) + (i % 7));
    const y = new Float64Array(100);
    addDelayedCircular(y, x, 13, 2);
    for (let i = 0; i < 100; i++) expect(y[i]).toBeCloseTo(2 * x[(i - 13 + 100) % 100], 12);
  });

  it.each([[0.25, 1000], [0.5, 5000], [0.73, 12000], [10.9, 3000], [0.5, 18000]])('delay %f samples of a %i Hz sine matches sin(ω(n − D))', (delay, f) => {
    const fs = 48000;
    const n = 4800; // 100 ms: every frequency here has whole cycles, so the loop is a true period
    const x = Float64Array.from({ length: n }, (_, i) => Math.sin(2 * Math.PI * f * i / fs));
    const y = new Float64Array(n);
    addDelayedCircular(y, x, delay, 1);
    let err = 0;
    for (let i = 0; i < n; i++) err = Math.max(err, Math.abs(y[i] - Math.sin(2 * Math.PI * f * (i - delay) / fs)));
    expect(err).toBeLessThan(2e-4); // Kaiser beta 8, 48 taps: error below -74 dB up to 0.375 fs
  });

  it('refuses negative or non-finite delays and length mismatches', () => {
    expect(() => addDelayedCircular(new Float64Array(4), new Float64Array(4), -1, 1)).toThrow(/delay must be/);
    expect(() => addDelayedCircular(new Float64Array(4), new Float64Array(4), NaN, 1)).toThrow(/delay must be/);
    expect(() => addDelayedCircular(new Float64Array(4), new Float64Array(5), 1, 1)).toThrow(/input has 5 samples/);
  });
});
