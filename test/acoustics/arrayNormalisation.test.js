import { describe, it, expect } from 'vitest';
import { arrayNormalisation, overlapKernel, NORMALISATION_RADIUS } from '../../src/acoustics/arrayNormalisation.js';

const R = NORMALISATION_RADIUS;
const at = (x, y = 0, z = 0) => ({ x, y, z });

describe('overlap kernel', () => {
  it('is 1 at d = 0 and 0 from the radius on', () => {
    expect(overlapKernel(0)).toBe(1);
    expect(overlapKernel(R)).toBe(0);
    expect(overlapKernel(3 * R)).toBe(0);
  });
  it('falls monotonically in between and is ½ half way (raised cosine)', () => {
    expect(overlapKernel(R / 2)).toBeCloseTo(0.5, 14);
    let prev = 1;
    for (let d = 0.01; d < R; d += 0.01) {
      const k = overlapKernel(d);
      expect(k).toBeLessThan(prev);
      prev = k;
    }
  });
});

describe('arrayNormalisation', () => {
  it.each([1, 2, 3, 5, 8])('%d coincident arrays get 1/√n each, so their powers sum to one', (n) => {
    const w = arrayNormalisation(Array.from({ length: n }, () => at(3, 4, 1.6)));
    for (const wi of w) expect(wi).toBeCloseTo(1 / Math.sqrt(n), 14);
    expect(w.reduce((s, wi) => s + wi * wi, 0)).toBeCloseTo(1, 14);
  });

  it('an isolated array keeps gain 1, next to a coincident pair elsewhere', () => {
    const w = arrayNormalisation([at(0), at(0), at(R + 0.01)]);
    expect(w[0]).toBeCloseTo(Math.SQRT1_2, 14);
    expect(w[1]).toBeCloseTo(Math.SQRT1_2, 14);
    expect(w[2]).toBe(1);
  });

  it('uses 3D distance between centres', () => {
    const w = arrayNormalisation([at(0, 0, 0), at(0, 0, R / 2)]);
    expect(w[0]).toBeCloseTo(1 / Math.sqrt(1.5), 14);
  });

  it('changes continuously and monotonically as two arrays move apart, from 1/√2 to 1', () => {
    const step = 0.001;
    // The raised cosine's slope is at most π/(2R); w = (1 + K)^(-1/2) has |dw/dd| ≤ ½·π/(2R).
    const maxJump = (0.5 * Math.PI / (2 * R)) * step * 1.0001;
    let prev = arrayNormalisation([at(0), at(0)])[0];
    expect(prev).toBeCloseTo(Math.SQRT1_2, 14);
    for (let d = step; d <= 1.5 * R; d += step) {
      const w = arrayNormalisation([at(0), at(d)]);
      expect(w[0]).toBe(w[1]);
      expect(w[0]).toBeGreaterThanOrEqual(prev);
      expect(w[0] - prev).toBeLessThanOrEqual(maxJump);
      prev = w[0];
    }
    expect(prev).toBe(1);
  });

  it('rejects bad input clearly', () => {
    expect(() => arrayNormalisation(/** @type {any} */ (null))).toThrow(/centres must be an array/);
    expect(() => arrayNormalisation([at(0)], 0)).toThrow(/radius/);
  });
});
