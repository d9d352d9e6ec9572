import { describe, it, expect } from 'vitest';
import { fft, realSpectrum, realSignal, nextPowerOfTwo } from '../../src/hrtf/decoder/fft.js';
import { rng } from '../ambisonics/support/math.js';

const rand = rng(5);

/** Direct DFT, X[k] = sum x[t] e^{-2 pi i k t / n}. */
function dft(re, im) {
  const n = re.length;
  const Xr = new Float64Array(n), Xi = new Float64Array(n);
  for (let k = 0; k < n; k++) for (let t = 0; t < n; t++) {
    const a = (-2 * Math.PI * k * t) / n;
    Xr[k] += re[t] * Math.cos(a) - im[t] * Math.sin(a);
    Xi[k] += re[t] * Math.sin(a) + im[t] * Math.cos(a);
  }
  return { Xr, Xi };
}

describe('radix-2 FFT', () => {
  it('matches a direct DFT for n = 1 .. 256', () => {
    for (let n = 1; n <= 256; n *= 2) {
      const re = Float64Array.from({ length: n }, () => rand() - 0.5);
      const im = Float64Array.from({ length: n }, () => rand() - 0.5);
      const { Xr, Xi } = dft(re, im);
      fft(re, im);
      for (let k = 0; k < n; k++) {
        expect(re[k]).toBeCloseTo(Xr[k], 11);
        expect(im[k]).toBeCloseTo(Xi[k], 11);
      }
    }
  });

  it('inverts itself', () => {
    const re = Float64Array.from({ length: 64 }, () => rand()), im = Float64Array.from({ length: 64 }, () => rand());
    const r0 = re.slice(), i0 = im.slice();
    fft(re, im);
    fft(re, im, true);
    for (let k = 0; k < 64; k++) { expect(re[k]).toBeCloseTo(r0[k], 13); expect(im[k]).toBeCloseTo(i0[k], 13); }
  });

  it('real helpers: half spectrum of a real signal and back, with zero padding', () => {
    const x = Float64Array.from({ length: 20 }, () => rand() - 0.5);
    const { re, im } = realSpectrum(x, 32);
    expect(re.length).toBe(17);
    const padded = new Float64Array(32); padded.set(x);
    const { Xr, Xi } = dft(padded, new Float64Array(32));
    for (let k = 0; k <= 16; k++) { expect(re[k]).toBeCloseTo(Xr[k], 12); expect(im[k]).toBeCloseTo(Xi[k], 12); }
    const y = realSignal(re, im, 32);
    for (let t = 0; t < 32; t++) expect(y[t]).toBeCloseTo(padded[t], 13);
  });

  it('refuses sizes that are not powers of two', () => {
    expect(() => fft(new Float64Array(12), new Float64Array(12))).toThrow(/power-of-two/);
    expect(() => fft(new Float64Array(8), new Float64Array(4))).toThrow(/same/);
    expect(() => realSignal(new Float64Array(4), new Float64Array(4), 8)).toThrow(/5 bins/);
    expect([1, 2, 3, 5, 64, 65].map(nextPowerOfTwo)).toEqual([1, 2, 4, 8, 64, 128]);
  });
});
