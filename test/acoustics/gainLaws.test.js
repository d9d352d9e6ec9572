import { describe, it, expect } from 'vitest';
import { distanceGain } from '../../src/acoustics/distanceGain.js';
import { directivityGain } from '../../src/acoustics/directivity.js';
import { nearFieldWeight, NEAR_FIELD_RADIUS } from '../../src/acoustics/nearField.js';
import { propagationDelay, SPEED_OF_SOUND } from '../../src/acoustics/propagation.js';
import { reflectionLowpassHz } from '../../src/acoustics/reflectionFilter.js';

describe('distance gain, eq. (6)', () => {
  it('falls as 1/r^α beyond 1 m: doubling the distance costs 20·α·log10(2) dB', () => {
    for (const a of [1, 1.4, 2]) {
      const dB = 20 * Math.log10(distanceGain(4, a, 1) / distanceGain(8, a, 1));
      expect(dB).toBeCloseTo(20 * a * Math.log10(2), 12);
    }
  });
  it('is linear from g0 at r = 0 to 1 at r = 1', () => {
    expect(distanceGain(0, 1.4, 0.2)).toBe(0.2);
    expect(distanceGain(0.5, 1.4, 0.2)).toBeCloseTo(0.6, 15);
    expect(distanceGain(1, 1.4, 0.2)).toBe(1);
  });
  it.each([[1.4, 1], [1.4, 0.1], [3, 0], [0.5, 2]])('is continuous at r = 1 (α = %d, g0 = %d)', (a, g0) => {
    expect(Math.abs(distanceGain(1 - 1e-9, a, g0) - distanceGain(1 + 1e-9, a, g0))).toBeLessThan(1e-8 * (1 + a + g0));
  });
});

describe('directivity, eq. (5)', () => {
  it('omni, cardioid and figure-of-eight at 0°, 90°, 180°', () => {
    const c = [1, 0, -1];
    expect(c.map((x) => directivityGain(1, x))).toEqual([1, 1, 1]);
    expect(c.map((x) => directivityGain(0.5, x))).toEqual([1, 0.5, 0]);
    expect(c.map((x) => directivityGain(0, x))).toEqual([1, 0, -1]);
  });
});

describe('near-field weight', () => {
  const R = NEAR_FIELD_RADIUS;
  it('is 0 at the speaker, 1 from the radius on, ½ half way (smoothstep)', () => {
    expect(nearFieldWeight(0)).toBe(0);
    expect(nearFieldWeight(R / 2)).toBeCloseTo(0.5, 15);
    expect(nearFieldWeight(R)).toBe(1);
    expect(nearFieldWeight(10)).toBe(1);
  });
  it('is C¹: its slope is 0 at both ends and has no jump anywhere', () => {
    const h = 1e-6;
    const slope = (r) => (nearFieldWeight(r + h) - nearFieldWeight(r - h)) / (2 * h);
    expect(Math.abs(slope(R))).toBeLessThan(1e-5);
    expect(Math.abs((nearFieldWeight(h) - nearFieldWeight(0)) / h)).toBeLessThan(1e-4);
    // Analytic slope of 3t² − 2t³ is 6t(1 − t)/R: compare on a grid.
    for (let r = 0.01; r < R; r += 0.01) expect(slope(r)).toBeCloseTo((6 * (r / R) * (1 - r / R)) / R, 5);
  });
});

describe('propagation delay, eq. (7)', () => {
  it('is r / 343 m/s', () => {
    expect(SPEED_OF_SOUND).toBe(343);
    expect(propagationDelay(343)).toBe(1);
    expect(propagationDelay(10)).toBeCloseTo(10 / 343, 15);
  });
});

describe('reflection low-pass', () => {
  it('none on the direct path; the cut-off halves with each reflection', () => {
    expect(reflectionLowpassHz(0)).toBeNull();
    expect(reflectionLowpassHz(2)).toBe(reflectionLowpassHz(1) / 2);
    expect(reflectionLowpassHz(1)).toBe(8000);
  });
  it('rejects other orders', () => {
    expect(() => reflectionLowpassHz(3)).toThrow(/order must be 0, 1 or 2/);
  });
});
