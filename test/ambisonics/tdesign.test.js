import { describe, it, expect } from 'vitest';
import { tDesign, tDesignDirections } from '../../src/ambisonics/tdesign.js';
import { realSH } from '../../src/ambisonics/sh.js';
import { designResidual, refineDesign } from '../../src/ambisonics/tdesign-refine.js';
import { rng } from './support/math.js';

// Hardin & Sloane's point counts for t = 1..21.
const COUNTS = [2, 4, 6, 12, 12, 24, 24, 36, 48, 60, 70, 84, 94, 108, 120, 144, 156, 180, 204, 216, 240];

/** (k-1)!! for k >= 0, with (-1)!! = 1. @param {number} k */
const dfact = (k) => (k <= 0 ? 1 : k * dfact(k - 2));

describe('spherical t-designs', () => {
  it('have the published point counts and unit vectors', () => {
    for (let t = 1; t <= 21; t++) {
      const xyz = tDesign(t);
      expect(xyz.length).toBe(3 * COUNTS[t - 1]);
      for (let q = 0; q < xyz.length; q += 3) expect(Math.hypot(xyz[q], xyz[q + 1], xyz[q + 2])).toBeCloseTo(1, 14);
    }
  });

  it('average every real SH of degree 1..t to zero (to 1e-10)', () => {
    for (let t = 1; t <= 21; t++) {
      const { azimuth, elevation } = tDesignDirections(t);
      const K = (t + 1) ** 2;
      const sum = new Float64Array(K);
      for (let q = 0; q < azimuth.length; q++) {
        const y = realSH(t, azimuth[q], elevation[q]);
        for (let i = 0; i < K; i++) sum[i] += y[i] / azimuth.length;
      }
      expect(sum[0]).toBeCloseTo(1, 14);
      for (let i = 1; i < K; i++) expect(Math.abs(sum[i])).toBeLessThan(1e-10);
    }
  });

  it('integrate monomials x^a y^b z^c (a+b+c <= t) exactly, independently of the SH code', () => {
    for (const t of [3, 5, 9, 13, 21]) {
      const xyz = tDesign(t);
      const L = xyz.length / 3;
      for (let a = 0; a <= t; a++) for (let b = 0; a + b <= t; b++) for (let c = 0; a + b + c <= t; c++) {
        let mean = 0;
        for (let q = 0; q < L; q++) mean += xyz[3 * q] ** a * xyz[3 * q + 1] ** b * xyz[3 * q + 2] ** c / L;
        // Mean over the unit sphere: (a-1)!!(b-1)!!(c-1)!! / (a+b+c+1)!! when all are even, else 0.
        const even = a % 2 === 0 && b % 2 === 0 && c % 2 === 0;
        const exact = even ? (dfact(a - 1) * dfact(b - 1) * dfact(c - 1)) / dfact(a + b + c + 1) : 0;
        expect(mean).toBeCloseTo(exact, 11);
      }
    }
  });

  it('returns fresh copies and rejects unknown degrees', () => {
    const a = tDesign(4);
    a[0] = 99;
    expect(tDesign(4)[0]).not.toBe(99);
    expect(() => tDesign(0)).toThrow(/1\.\.21/);
    expect(() => tDesign(22)).toThrow(/1\.\.21/);
    expect(() => tDesign(2.5)).toThrow(/1\.\.21/);
  });

  it('refinement pulls a perturbed design back to an exact one', () => {
    const rand = rng(3);
    const start = tDesign(7).map((v) => v + 2e-3 * (rand() - 0.5));
    const before = Math.max(...designResidual(7, start).map(Math.abs));
    const { xyz, residual } = refineDesign(7, start);
    expect(before).toBeGreaterThan(1e-5);
    expect(residual).toBeLessThan(1e-13);
    expect(Math.max(...designResidual(7, xyz).map(Math.abs))).toBeLessThan(1e-13);
  });
});
