import { describe, it, expect } from 'vitest';
import sht from 'spherical-harmonic-transform';
import { shBasis, realSH, shMatrix } from '../../src/ambisonics/sh.js';
import { rng, randomDirection, toVec, legendreP, sphereQuadrature } from './support/math.js';

const rand = rng(7);
const directions = Array.from({ length: 40 }, () => randomDirection(rand));
// The poles and the horizon are edge cases of the recursion.
directions.push([0.3, Math.PI / 2], [-2, -Math.PI / 2], [1.1, 0], [Math.PI, 0]);

/** Closed forms in Cartesian coordinates (N3D, no Condon-Shortley phase). */
const closed = {
  0: () => 1,
  1: (x, y) => Math.sqrt(3) * y,
  2: (x, y, z) => Math.sqrt(3) * z,
  3: (x) => Math.sqrt(3) * x,
  4: (x, y) => Math.sqrt(15) * x * y,
  5: (x, y, z) => Math.sqrt(15) * y * z,
  6: (x, y, z) => (Math.sqrt(5) / 2) * (3 * z * z - 1),
  7: (x, y, z) => Math.sqrt(15) * x * z,
  8: (x, y) => (Math.sqrt(15) / 2) * (x * x - y * y),
  9: (x, y) => Math.sqrt(35 / 8) * (3 * x * x * y - y * y * y),
  12: (x, y, z) => (Math.sqrt(7) / 2) * (5 * z ** 3 - 3 * z),
  15: (x, y) => Math.sqrt(35 / 8) * (x ** 3 - 3 * x * y * y),
  20: (x, y, z) => (3 / 8) * (35 * z ** 4 - 30 * z * z + 3),
  24: (x, y) => ((3 * Math.sqrt(35)) / 8) * (x ** 4 - 6 * x * x * y * y + y ** 4),
};

describe('real spherical harmonics (3D, ACN/N3D)', () => {
  it('matches closed forms of orders 0-2 and some of orders 3-4', () => {
    for (const [az, el] of directions) {
      const [x, y, z] = toVec(az, el);
      const Y = shBasis('3D', 4, az, el);
      for (const [acn, f] of Object.entries(closed)) {
        expect(Y[Number(acn)]).toBeCloseTo(/** @type {any} */ (f)(x, y, z), 12);
      }
    }
  });

  it("agrees with spherical-harmonic-transform's computeRealSH up to order 15", () => {
    // computeRealSH(N, [[azimuth, elevation], ...]) returns channel-major arrays, radians.
    const ref = sht.computeRealSH(15, directions);
    let worst = 0;
    directions.forEach(([az, el], d) => {
      const Y = realSH(15, az, el);
      for (let i = 0; i < 256; i++) worst = Math.max(worst, Math.abs(Y[i] - ref[i][d]));
    });
    expect(worst).toBeLessThan(1e-12);
  });

  it('is orthonormal in the mean over the sphere up to order 15', () => {
    const Q = sphereQuadrature(17); // exact to degree 33 >= 30
    const Y = shMatrix('3D', 4, Q.az, Q.el);
    const big = Q.az.map((a, i) => realSH(15, a, Q.el[i]));
    for (const [rows, K] of [[Y, 25], [null, 256]]) {
      let worst = 0;
      for (let i = 0; i < K; i++) for (let j = 0; j <= i; j++) {
        let s = 0;
        for (let q = 0; q < Q.w.length; q++) {
          const yi = rows ? rows[q * K + i] : big[q][i];
          const yj = rows ? rows[q * K + j] : big[q][j];
          s += Q.w[q] * yi * yj;
        }
        worst = Math.max(worst, Math.abs(s - (i === j ? 1 : 0)));
      }
      expect(worst).toBeLessThan(1e-12);
    }
  });

  it('obeys the addition theorem sum_m Y_nm(a) Y_nm(b) = (2n+1) P_n(cos gamma)', () => {
    for (let k = 0; k + 1 < directions.length; k += 2) {
      const [a1, e1] = directions[k], [a2, e2] = directions[k + 1];
      const u = toVec(a1, e1), v = toVec(a2, e2);
      const cosg = u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
      const Ya = realSH(15, a1, e1), Yb = realSH(15, a2, e2);
      for (let n = 0; n <= 15; n++) {
        let s = 0;
        for (let m = -n; m <= n; m++) s += Ya[n * n + n + m] * Yb[n * n + n + m];
        expect(s).toBeCloseTo((2 * n + 1) * legendreP(n, cosg), 9);
      }
    }
  });
});

describe('2D circular harmonics', () => {
  it('is [1, sqrt2 sin phi, sqrt2 cos phi, ...] and ignores elevation', () => {
    const Y = shBasis('2D', 15, 0.7, 0.4);
    expect(Y[0]).toBe(1);
    for (let m = 1; m <= 15; m++) {
      expect(Y[2 * m - 1]).toBeCloseTo(Math.SQRT2 * Math.sin(m * 0.7), 14);
      expect(Y[2 * m]).toBeCloseTo(Math.SQRT2 * Math.cos(m * 0.7), 14);
    }
    expect(Array.from(shBasis('2D', 15, 0.7, -1.2))).toEqual(Array.from(Y));
  });

  it('is orthonormal in the mean over the circle', () => {
    const P = 64;
    const Y = Array.from({ length: P }, (_, p) => shBasis('2D', 15, (2 * Math.PI * p) / P, 0));
    for (let i = 0; i < 31; i++) for (let j = 0; j < 31; j++) {
      let s = 0;
      for (let p = 0; p < P; p++) s += Y[p][i] * Y[p][j] / P;
      expect(s).toBeCloseTo(i === j ? 1 : 0, 12);
    }
  });
});

describe('mixed order', () => {
  it('is the 3D first order followed by the sectoral N3D pairs', () => {
    for (const [az, el] of directions) {
      const M = shBasis('mixed', 10, az, el);
      const F = realSH(10, az, el);
      expect(M.length).toBe(22);
      for (let i = 0; i < 4; i++) expect(M[i]).toBeCloseTo(F[i], 13);
      for (let m = 2; m <= 10; m++) {
        expect(M[2 * m]).toBeCloseTo(F[m * m], 12); // Y_m^-m
        expect(M[2 * m + 1]).toBeCloseTo(F[m * m + 2 * m], 12); // Y_m^m
      }
    }
  });

  it('is orthonormal over the sphere', () => {
    const Q = sphereQuadrature(12);
    const Y = shMatrix('mixed', 10, Q.az, Q.el);
    for (let i = 0; i < 22; i++) for (let j = 0; j < 22; j++) {
      let s = 0;
      for (let q = 0; q < Q.w.length; q++) s += Q.w[q] * Y[q * 22 + i] * Y[q * 22 + j];
      expect(s).toBeCloseTo(i === j ? 1 : 0, 11);
    }
  });
});

describe('bad input', () => {
  it('throws readable errors instead of returning NaN', () => {
    expect(() => shBasis('3D', 1, NaN, 0)).toThrow(/finite/);
    expect(() => shBasis('3D', 1, 0, Infinity)).toThrow(/finite/);
    expect(() => shBasis('3D', 5, 0, 0)).toThrow(/0 to 4/);
    expect(() => shBasis('3D', 2, 0, 0, new Float64Array(4))).toThrow(/9 entries/);
    expect(() => realSH(-1, 0, 0)).toThrow(/non-negative integer/);
    expect(() => shMatrix('2D', 1, [0, 1], [0])).toThrow(/lengths differ/);
  });
});
