import { describe, it, expect } from 'vitest';
import { gridWeights } from '../../src/hrtf/decoder/quadrature.js';
import { leastSquaresProjector } from '../../src/hrtf/decoder/least-squares.js';
import { fibonacciGrid } from '../ambisonics/support/synthetic-hrir.js';
import { rng } from '../ambisonics/support/math.js';

/** KEMAR-like ring grid, nothing below -40 degrees. */
function ringGrid() {
  const rings = [[-40, 56], [-30, 60], [-20, 72], [-10, 72], [0, 72], [10, 72], [20, 72], [30, 60], [40, 56],
    [50, 45], [60, 36], [70, 24], [80, 12], [90, 1]];
  const az = [], el = [];
  for (const [e, n] of rings) for (let i = 0; i < n; i++) { az.push((2 * Math.PI * i) / n); el.push((e * Math.PI) / 180); }
  return { azimuth: Float64Array.from(az), elevation: Float64Array.from(el) };
}

describe('grid quadrature weights', () => {
  it('cover a complete near-uniform grid with nearly equal cells', () => {
    const g = fibonacciGrid(400);
    const { weights, covered } = gridWeights(g.azimuth, g.elevation);
    expect(covered).toBe(1);
    expect(weights.reduce((a, b) => a + b, 0)).toBeCloseTo(1, 12);
    for (const w of weights) expect(Math.abs(w * 400 - 1)).toBeLessThan(0.35);
    // Means over the sphere of z^2 and x^2 y^2 are 1/3 and 1/15.
    let z2 = 0, x2y2 = 0;
    weights.forEach((w, q) => {
      const c = Math.cos(g.elevation[q]);
      z2 += w * Math.sin(g.elevation[q]) ** 2;
      x2y2 += w * (c * Math.cos(g.azimuth[q])) ** 2 * (c * Math.sin(g.azimuth[q])) ** 2;
    });
    expect(z2).toBeCloseTo(1 / 3, 2);
    expect(x2y2).toBeCloseTo(1 / 15, 2);
  });

  it('give a hole in the grid no weight and weight sparse rings more', () => {
    const g = ringGrid();
    const { weights, covered } = gridWeights(g.azimuth, g.elevation);
    // True coverage of el >= -40 deg is (1 + sin 40deg)/2 = 0.821; cells on the rim may reach one
    // grid spacing (10 deg) further, up to (1 + sin 50deg)/2 = 0.883.
    expect(covered).toBeGreaterThan((1 + Math.sin((40 * Math.PI) / 180)) / 2);
    expect(covered).toBeLessThan((1 + Math.sin((50 * Math.PI) / 180)) / 2 + 0.005);
    expect(weights.reduce((a, b) => a + b, 0)).toBeCloseTo(covered, 12);
    // Each ring of a 10-degree grid owns the band +-5 degrees around it, whatever its point count.
    const ringSum = (deg) => weights.filter((_, q) => Math.abs(g.elevation[q] - (deg * Math.PI) / 180) < 1e-9).reduce((a, b) => a + b, 0);
    const band = (lo, hi) => (Math.sin((hi * Math.PI) / 180) - Math.sin((lo * Math.PI) / 180)) / 2;
    expect(ringSum(0)).toBeCloseTo(band(-5, 5), 2);
    expect(ringSum(60)).toBeCloseTo(band(55, 65), 2);
  });

  it('handles a single direction and rejects mismatched input', () => {
    expect(gridWeights([0], [0]).covered).toBe(1);
    expect(() => gridWeights([0, 1], [0])).toThrow(/matching/);
  });
});

describe('regularised least-squares projector', () => {
  it('inverts the basis exactly without regularisation and shrinks with it', () => {
    const rand = rng(9);
    const M = 30, K = 6;
    const Y = Float64Array.from({ length: M * K }, () => rand() - 0.5);
    const w = Float64Array.from({ length: M }, () => 0.5 + rand());
    const P = leastSquaresProjector(Y, w, K, 0);
    for (let i = 0; i < K; i++) for (let j = 0; j < K; j++) {
      let s = 0;
      for (let q = 0; q < M; q++) s += P[i * M + q] * Y[q * K + j];
      expect(s).toBeCloseTo(i === j ? 1 : 0, 11);
    }
    const Pr = leastSquaresProjector(Y, w, K, 0.5);
    const norm = (A) => Math.hypot(...A);
    expect(norm(Pr)).toBeLessThan(norm(P));
  });

  it('stays solvable on a rank-deficient problem thanks to Tikhonov, and says so without it', () => {
    const Y = Float64Array.of(1, 1, 2, 2, 3, 3); // two identical columns
    const w = Float64Array.of(1, 1, 1);
    expect(() => leastSquaresProjector(Y, w, 2, 0)).toThrow(/regularisation/);
    const P = leastSquaresProjector(Y, w, 2, 1e-3);
    for (const v of P) expect(Number.isFinite(v)).toBe(true);
  });
});
