import { describe, it, expect } from 'vitest';
import { maxReDegreeWeights, maxReChannelWeights } from '../../src/ambisonics/maxre.js';
import { legendreP, gaussLegendre } from './support/math.js';

/** r_E of the axisymmetric 3D pattern g(mu) = sum (2n+1) a_n P_n(mu), by Gauss-Legendre. */
function rE3D(a) {
  const { x, w } = gaussLegendre(40);
  let num = 0, den = 0;
  for (let i = 0; i < x.length; i++) {
    let g = 0;
    a.forEach((an, n) => { g += (2 * n + 1) * an * legendreP(n, x[i]); });
    num += w[i] * g * g * x[i];
    den += w[i] * g * g;
  }
  return num / den;
}

/** r_E of the 2D pattern g(phi) = a_0 + 2 sum a_m cos(m phi), on a fine circle. */
function rE2D(a) {
  let num = 0, den = 0;
  for (let p = 0; p < 720; p++) {
    const phi = (2 * Math.PI * p) / 720;
    let g = a[0];
    for (let m = 1; m < a.length; m++) g += 2 * a[m] * Math.cos(m * phi);
    num += g * g * Math.cos(phi);
    den += g * g;
  }
  return num / den;
}

describe('max-rE weights', () => {
  it('3D: a_n = P_n(r_E) with r_E the largest root of P_{N+1}', () => {
    // Largest roots of P_2, P_3, P_4 in closed form.
    const roots = [1 / Math.sqrt(3), Math.sqrt(3 / 5), Math.sqrt((3 + 2 * Math.sqrt(6 / 5)) / 7)];
    roots.forEach((r, k) => {
      const w = maxReDegreeWeights('3D', k + 1);
      for (let n = 0; n <= k + 1; n++) expect(w[n]).toBeCloseTo(legendreP(n, r), 13);
    });
    const w4 = maxReDegreeWeights('3D', 4);
    const r = w4[1]; // a_1 = P_1(r_E) = r_E
    expect(legendreP(5, r)).toBeCloseTo(0, 13);
    for (let x = r + 1e-3; x <= 1; x += 1e-3) expect(legendreP(5, x)).toBeGreaterThan(0);
  });

  it('3D: the weights maximise r_E, which equals the largest root', () => {
    for (let N = 1; N <= 4; N++) {
      const w = Array.from(maxReDegreeWeights('3D', N));
      const best = rE3D(w);
      expect(best).toBeCloseTo(w[1], 10);
      for (let n = 1; n <= N; n++) for (const d of [-0.02, 0.02]) {
        const p = w.slice();
        p[n] += d;
        expect(rE3D(p)).toBeLessThan(best);
      }
    }
  });

  it('2D: a_n = cos(n pi / (2N+2)), maximising r_E = cos(pi / (2N+2))', () => {
    for (let N = 1; N <= 15; N++) {
      const w = Array.from(maxReDegreeWeights('2D', N));
      for (let n = 0; n <= N; n++) expect(w[n]).toBeCloseTo(Math.cos((n * Math.PI) / (2 * N + 2)), 14);
      const best = rE2D(w);
      expect(best).toBeCloseTo(Math.cos(Math.PI / (2 * N + 2)), 10);
      const p = w.slice();
      p[N] += 0.02;
      expect(rE2D(p)).toBeLessThan(best);
    }
  });

  it('mixed: the 2D weights of the same order on every channel of a degree', () => {
    const w = maxReChannelWeights('mixed', 3);
    const c = (n) => Math.cos((n * Math.PI) / 8);
    [c(0), c(1), c(1), c(1), c(2), c(2), c(3), c(3)].forEach((v, i) => expect(w[i]).toBeCloseTo(v, 14));
  });

  it('energy normalisation keeps the sum of squared channel weights equal to the channel count', () => {
    for (const [type, N, K] of [['3D', 4, 25], ['2D', 7, 15], ['mixed', 5, 12]]) {
      const a = maxReChannelWeights(type, N);
      const e = maxReChannelWeights(type, N, { normalization: 'energy' });
      expect(e.reduce((s, v) => s + v * v, 0)).toBeCloseTo(K, 12);
      // Same shape, only scaled.
      for (let i = 0; i < K; i++) expect(e[i] / e[0]).toBeCloseTo(a[i] / a[0], 13);
      expect(a[0]).toBe(1);
    }
  });

  it('order 0 is a single unit weight; bad options are refused', () => {
    expect(Array.from(maxReDegreeWeights('3D', 0))).toEqual([1]);
    expect(() => maxReDegreeWeights('3D', 2, { normalization: /** @type {any} */ ('loud') })).toThrow(/amplitude/);
    expect(() => maxReDegreeWeights('2D', 16)).toThrow(/0 to 15/);
  });
});
