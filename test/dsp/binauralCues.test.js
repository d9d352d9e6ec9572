import { describe, it, expect } from 'vitest';
import { ildDb, itdSeconds, thirdOctaveCentres, bandEnergies, logSpectralDistanceDb } from '../../src/dsp/binauralCues.js';

const FS = 48000;
// A Gaussian-windowed 800 Hz burst centred at t0, sampled from its continuous formula, so a
// fractional delay is exact.
function burst(t0, n = 256) {
  const x = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    const t = i / FS - t0;
    x[i] = Math.exp(-((t / 0.0004) ** 2)) * Math.cos(2 * Math.PI * 800 * t);
  }
  return x;
}

describe('binaural cues', () => {
  it('ITD recovers a fractional delay to within 1 us, both signs', () => {
    for (const tau of [0.00031, -0.00052, 0.0000123, 0.00071]) {
      const l = burst(0.0025), r = burst(0.0025 + tau);
      expect(Math.abs(itdSeconds(l, r, FS) - tau) * 1e6).toBeLessThan(1);
    }
  });
  it('ILD of a right ear at half amplitude is 20 log10 2 dB', () => {
    const l = burst(0.001), r = l.map((v) => v / 2);
    expect(ildDb(l, r)).toBeCloseTo(20 * Math.log10(2), 10);
  });
  it('third-octave centres follow 1000 * 2^(k/3) and band energies sum a flat spectrum', () => {
    const c = thirdOctaveCentres(125, 16000);
    expect(c.length).toBe(22);
    expect(c[0]).toBeCloseTo(125, 6);
    const imp = new Float64Array(16); imp[0] = 1;
    // |X(f)| = 1: band energy = number of bins in [fc 2^-1/6, fc 2^1/6) ~ bandwidth * N / fs
    const e = bandEnergies(imp, FS, c, 4096);
    for (let b = 5; b < c.length; b++) {
      const bw = c[b] * (2 ** (1 / 6) - 2 ** (-1 / 6));
      expect(Math.abs(e[b] - (bw * 4096) / FS)).toBeLessThanOrEqual(1);
    }
  });
  it('log-spectral distance: 0 for equal spectra, |20 log10 g| for a gain g', () => {
    const x = burst(0.001, 128), c = thirdOctaveCentres(200, 8000);
    const a = bandEnergies(x, FS, c);
    expect(logSpectralDistanceDb(a, a)).toBe(0);
    expect(logSpectralDistanceDb(bandEnergies(x.map((v) => 3 * v), FS, c), a)).toBeCloseTo(20 * Math.log10(3), 9);
  });
  it('rejects silent ears and mismatched band sets', () => {
    expect(() => ildDb(new Float64Array(4), burst(0.001))).toThrow(/energy/);
    expect(() => logSpectralDistanceDb([1], [1, 2])).toThrow(/same/);
  });
});
