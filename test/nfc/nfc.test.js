import { describe, it, expect } from 'vitest';
import { nfcSections, nfcAnalogResponse, clampNfcDistance, nfcMinDistance } from '../../src/acoustics/nfc.js';
import { reverseBesselRoots } from '../../src/acoustics/besselRoots.js';
import { nfcClosedForm, cascadeResponse } from './closedForm.js';

const RATES = [22050, 44100, 48000, 96000];
const RADII = [0.5, 1, 1.5, 5];
const dB = (re, im) => 10 * Math.log10(re * re + im * im);

function distances(R, n) {
  const lo = nfcMinDistance(R, n);
  const out = [];
  for (let i = 0; i <= 12; i++) out.push(lo * Math.pow(1000 / lo, i / 12));
  return out;
}

describe('reversed Bessel roots', () => {
  it('are roots of sum (n+k)!/((n-k)! k! 2^k) x^(n-k) for n = 1..15', () => {
    for (let n = 1; n <= 15; n++) {
      const { real, complex } = reverseBesselRoots(n);
      expect(real.length + 2 * complex.length).toBe(n);
      for (const q of [...real.map((x) => ({ re: x, im: 0 })), ...complex]) {
        let pr = 0, pi = 0, scale = 0;
        const mag = Math.hypot(q.re, q.im), ang = Math.atan2(q.im, q.re);
        for (let k = 0; k <= n; k++) {
          let a = 1;
          for (let i = n - k + 1; i <= n + k; i++) a *= i;
          for (let i = 2; i <= k; i++) a /= i;
          a /= 2 ** k;
          const m = a * mag ** (n - k);
          pr += m * Math.cos((n - k) * ang);
          pi += m * Math.sin((n - k) * ang);
          scale += m;
        }
        expect(Math.hypot(pr, pi) / scale).toBeLessThan(1e-13);
        expect(q.re).toBeLessThan(0);
      }
    }
  });
  it('match the tabulated Bessel-filter poles of degree 3', () => {
    // theta_3 = x^3 + 6x^2 + 15x + 15 (Bessel-filter tables, delay-normalised)
    const { real, complex } = reverseBesselRoots(3);
    expect(real[0]).toBeCloseTo(-2.3221853546, 9);
    expect(complex[0].re).toBeCloseTo(-1.8389073227, 9);
    expect(complex[0].im).toBeCloseTo(1.7543809598, 9);
  });
});

describe('nfcAnalogResponse', () => {
  it('equals the ratio of Daniel near-field sums F_n(r)/F_n(R)', () => {
    for (const n of [1, 2, 3, 5, 8, 12, 15]) {
      for (const [r, R] of [[0.3, 1], [2, 1], [10, 0.5], [0.7, 5]]) {
        for (const f of [5, 50, 200, 1000, 5000, 20000]) {
          const h = nfcAnalogResponse(n, r, R, f);
          const [a, b] = nfcClosedForm(n, r, R, f);
          expect(Math.hypot(h.re - a, h.im - b) / Math.hypot(a, b), `n${n} r${r} R${R} f${f}`).toBeLessThan(1e-9);
        }
      }
    }
  });
  it('tends to (R/r)^n at low and 1 at high frequency', () => {
    for (const n of [1, 4, 15]) {
      const lo = nfcAnalogResponse(n, 0.8, 1.2, 1e-3), hi = nfcAnalogResponse(n, 0.8, 1.2, 1e7);
      expect(Math.hypot(lo.re, lo.im) / (1.2 / 0.8) ** n).toBeCloseTo(1, 6);
      expect(Math.hypot(hi.re, hi.im)).toBeCloseTo(1, 6);
    }
  });
});

describe('nfcSections', () => {
  it('has ceil(n/2) sections; first-order ones have b2 = a2 = 0', () => {
    for (let n = 0; n <= 15; n++) {
      const s = nfcSections(n, 0.7, 1.5, 48000);
      expect(s.length).toBe(Math.ceil(n / 2));
      if (n % 2) expect([s[0].b2, s[0].a2]).toEqual([0, 0]);
    }
  });

  it('without prewarping is exactly the bilinear image: H_d(f) = H_a((fs/pi) tan(pi f/fs))', () => {
    for (const fs of [22050, 48000]) {
      for (const n of [1, 2, 3, 6, 9, 15]) {
        for (const [r, R] of [[0.4, 1], [3, 1], [50, 0.5], [1.2, 5]]) {
          const secs = nfcSections(n, r, R, fs, { prewarp: false });
          for (let f = 20; f < 0.45 * fs; f *= 1.3) {
            const fw = (fs / Math.PI) * Math.tan((Math.PI * f) / fs);
            const [x, y] = cascadeResponse(secs, f, fs);
            const [a, b] = nfcClosedForm(n, r, R, fw);
            expect(Math.hypot(x - a, y - b) / Math.max(Math.hypot(a, b), 1e-6), `fs${fs} n${n} r${r} f${f}`).toBeLessThan(1e-8);
          }
        }
      }
    }
  });

  it('matches the analogue magnitude below fs/4 within 0.2 dB * (48 kHz / fs)^2 (0.05 dB for n <= 4)', () => {
    for (const fs of RATES) {
      for (const n of [1, 2, 3, 4, 6, 10, 15]) {
        const tol = (n <= 4 ? 0.05 : 0.2) * (48000 / fs) ** 2;
        for (const R of RADII) {
          for (const r of distances(R, n)) {
            const secs = nfcSections(n, r, R, fs);
            const ref = Math.max(1, (R / r) ** n);
            for (let f = 10; f < fs / 4; f *= 1.08) {
              const [a, b] = nfcClosedForm(n, r, R, f);
              // Below -60 dB of the filter's largest gain the decibel error says nothing audible.
              if (Math.hypot(a, b) < 1e-3 * ref) continue;
              const [x, y] = cascadeResponse(secs, f, fs);
              expect(Math.abs(dB(x, y) - dB(a, b)), `fs${fs} n${n} R${R} r${r.toFixed(3)} f${f.toFixed(0)}`).toBeLessThan(tol);
            }
          }
        }
      }
    }
  });

  it('has DC gain (R/r)^n and gain 1 at fs/2, for every n, r, R, fs', () => {
    for (const fs of RATES) {
      for (let n = 1; n <= 15; n++) {
        for (const R of RADII) {
          for (const r of distances(R, n)) {
            let dc = 1, ny = 1;
            for (const s of nfcSections(n, r, R, fs)) {
              dc *= (s.b0 + s.b1 + s.b2) / (1 + s.a1 + s.a2);
              ny *= (s.b0 - s.b1 + s.b2) / (1 - s.a1 + s.a2);
            }
            // Direct-form coefficients of a far source's zeros (near z = 1) lose digits to
            // cancellation in b0 + b1 + b2 (1e-5 relative at r = 1 km, where the gain is 1e-50; 3e-10 absolute at worst):
            // relative accuracy is asserted up to 10 m, absolute accuracy everywhere.
            const want = (R / r) ** n;
            if (r <= 10) expect(Math.abs(dc / want - 1)).toBeLessThan(1e-9);
            expect(Math.abs(dc - want) / Math.max(1, want)).toBeLessThan(1e-9);
            expect(ny).toBeCloseTo(1, 9);
          }
        }
      }
    }
  });

  it('is the identity for r = R', () => {
    for (const n of [1, 2, 7, 15]) {
      for (const s of nfcSections(n, 1.5, 1.5, 44100)) expect(s).toEqual({ b0: 1, b1: 0, b2: 0, a1: 0, a2: 0 });
    }
  });

  it('is stable: all poles inside the unit circle, n <= 15, r in [clamp, 1 km], R in [0.5, 5], fs 22.05-96 kHz', () => {
    for (const fs of RATES) {
      for (let n = 1; n <= 15; n++) {
        for (const R of RADII) {
          for (const r of distances(R, n)) {
            for (const s of nfcSections(n, r, R, fs)) {
              // Roots of z^2 + a1 z + a2 (or z + a1).
              const disc = s.a1 * s.a1 - 4 * s.a2;
              let rho;
              if (s.a2 === 0) rho = Math.abs(s.a1);
              else if (disc < 0) rho = Math.sqrt(s.a2);
              else rho = Math.max(Math.abs((-s.a1 + Math.sqrt(disc)) / 2), Math.abs((-s.a1 - Math.sqrt(disc)) / 2));
              expect(rho).toBeLessThan(1);
              for (const v of Object.values(s)) expect(Number.isFinite(v)).toBe(true);
            }
          }
        }
      }
    }
  });

  it('accepts a plane wave (r = Infinity): zero DC gain, gain 1 at fs/2', () => {
    const s = nfcSections(3, Infinity, 1, 48000);
    let dc = 1;
    for (const q of s) dc *= (q.b0 + q.b1 + q.b2) / (1 + q.a1 + q.a2);
    expect(Math.abs(dc)).toBeLessThan(1e-12);
    const [x, y] = cascadeResponse(s, 24000, 48000);
    expect(Math.hypot(x, y)).toBeCloseTo(1, 9);
  });

  it('rejects bad input with a message', () => {
    expect(() => nfcSections(-1, 1, 1, 48000)).toThrow(/degree/);
    expect(() => nfcSections(2.5, 1, 1, 48000)).toThrow(/degree/);
    expect(() => nfcSections(2, 0, 1, 48000)).toThrow(/distance/);
    expect(() => nfcSections(2, NaN, 1, 48000)).toThrow(/distance/);
    expect(() => nfcSections(2, 1, Infinity, 48000)).toThrow(/reference radius/);
    expect(() => nfcSections(2, 1, 1, 0)).toThrow(/sampleRate/);
    expect(() => nfcAnalogResponse(2, 1, 1, -5)).toThrow(/frequency/);
  });
});

describe('clampNfcDistance', () => {
  it('limits the top-degree boost (R/r)^order to maxBoostDb', () => {
    for (const [R, order, maxDb] of [[1, 4, 24], [2, 15, 24], [0.5, 1, 12], [1.5, 10, 30]]) {
      const r = clampNfcDistance(0, R, order, maxDb);
      expect(20 * order * Math.log10(R / r)).toBeCloseTo(maxDb, 9);
      expect(clampNfcDistance(r / 2, R, order, maxDb)).toBeCloseTo(r, 12);
    }
  });
  it('leaves distances above the bound, and order 0, unchanged; default is 24 dB', () => {
    expect(clampNfcDistance(0.9, 1, 4)).toBe(0.9);
    expect(clampNfcDistance(25, 1, 15)).toBe(25);
    expect(clampNfcDistance(0.01, 1, 0)).toBe(0.01);
    expect(clampNfcDistance(0, 1, 2)).toBeCloseTo(10 ** (-24 / 40), 12);
  });
  it('rejects bad input with a message', () => {
    expect(() => clampNfcDistance(NaN, 1, 2)).toThrow(/distance/);
    expect(() => clampNfcDistance(-1, 1, 2)).toThrow(/distance/);
    expect(() => clampNfcDistance(1, 0, 2)).toThrow(/reference radius/);
    expect(() => clampNfcDistance(1, 1, 1.5)).toThrow(/order/);
    expect(() => clampNfcDistance(1, 1, 2, NaN)).toThrow(/maxBoostDb/);
  });
});
