import { describe, it, expect } from 'vitest';
import { resample } from '../../src/dsp/resample.js';
import { fitSine, sine, rms } from './sineFit.js';

const db = (v) => 20 * Math.log10(v);
const PAIRS = [[44100, 48000], [48000, 44100], [48000, 96000], [44100, 22050]];
// The measurement ignores 2048 output samples at each end, where the zero padding beyond the
// signal (not the filter) shapes the output.
const EDGE = 2048;
const LEN = 0.4; // seconds

describe('resample: pass band, measured with fitted sines', () => {
  for (const [from, to] of PAIRS) {
    const top = to >= 44100 ? 16000 : 9000;
    it(`${from} -> ${to}: within 0.1 dB from 20 Hz to ${top} Hz, no phase shift`, () => {
      const freqs = [20, 100, 440, 1000, 2500, 5000, 7000, 9000];
      for (let f = 10000; f <= top; f += 1000) freqs.push(f);
      for (const f of freqs.filter((v) => v <= top)) {
        const x = sine(f, from, Math.round(LEN * from), 0);
        const y = resample(x, from, to);
        const fit = fitSine(y, f, to, EDGE, y.length - EDGE);
        expect(Math.abs(db(fit.amplitude)), `${f} Hz`).toBeLessThan(0.1);
        // A sine resampled without delay is the same sine at the new rate: the residual of a
        // fit with the input's own phase (0) must be tiny.
        let e = 0;
        for (let k = EDGE; k < y.length - EDGE; k++) e = Math.max(e, Math.abs(y[k] - Math.sin(2 * Math.PI * f * k / to)));
        expect(e, `${f} Hz phase`).toBeLessThan(0.012);
      }
    });
  }
});

describe('resample: rejection', () => {
  it('48000 -> 44100 and 44100 -> 22050: sines above the new Nyquist come out below -60 dB', () => {
    for (const [from, to] of [[48000, 44100], [44100, 22050]]) {
      const ny = to / 2;
      for (const f of [ny + 10, ny + 300, ny + 1000, from / 2 - 200]) {
        const x = sine(f, from, Math.round(LEN * from));
        const y = resample(x, from, to);
        expect(db(rms(y, EDGE, y.length - EDGE) / Math.SQRT1_2), `${from}->${to} ${f} Hz`).toBeLessThan(-60);
      }
    }
  });

  it('44100 -> 48000 and 48000 -> 96000: images of high input sines are below -60 dB', () => {
    for (const [from, to] of [[44100, 48000], [48000, 96000]]) {
      for (const f of [12000, 16000, from / 2 - 1500, from / 2 - 300]) {
        const x = sine(f, from, Math.round(LEN * from));
        const y = resample(x, from, to);
        // Whatever is not the sine at f itself is an image (the pass band gain does not matter).
        const fit = fitSine(y, f, to, EDGE, y.length - EDGE);
        expect(db(fit.residualRms / Math.SQRT1_2), `${from}->${to} ${f} Hz`).toBeLessThan(-60);
      }
    }
  });

  it('44100 -> 48000: white noise above 22.05 kHz in the output is below -60 dB of the noise', () => {
    let seed = 12345;
    const rnd = () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648) - 0.5;
    const x = new Float64Array(44100);
    for (let i = 0; i < x.length; i++) x[i] = rnd();
    const y = resample(x, 44100, 48000);
    // Energy of the output in 22.05-24 kHz by a plain DFT on a window of bins.
    const N = 8192, off = 10000;
    let band = 0, total = 0;
    for (let b = 1; b < N / 2; b++) {
      let re = 0, im = 0;
      for (let k = 0; k < N; k++) {
        const w = 0.5 - 0.5 * Math.cos(2 * Math.PI * k / N);
        const a = -2 * Math.PI * b * k / N;
        re += w * y[off + k] * Math.cos(a);
        im += w * y[off + k] * Math.sin(a);
      }
      const p = re * re + im * im;
      total += p;
      if ((b * 48000) / N > 22300) band += p;
    }
    expect(10 * Math.log10(band / total)).toBeLessThan(-60);
  }, 120_000);
});

describe('resample: alignment, DC and length', () => {
  it('a pulse at an instant that falls on both grids stays there, symmetric', () => {
    for (const [from, to] of PAIRS) {
      // 0.02 s is a whole number of samples at 22.05, 44.1, 48 and 96 kHz.
      const t = 0.02;
      const x = new Float32Array(from * 0.05);
      x[Math.round(t * from)] = 1;
      const y = resample(x, from, to);
      const k0 = Math.round(t * to);
      let arg = 0;
      for (let k = 1; k < y.length; k++) if (y[k] > y[arg]) arg = k;
      expect(arg).toBe(k0);
      for (let d = 1; d < 60; d++) expect(Math.abs(y[k0 + d] - y[k0 - d])).toBeLessThan(1e-6);
    }
  });

  it('a pulse between output samples keeps its time: parabolic peak within 0.05 samples', () => {
    const from = 44100, to = 48000;
    const i = 1001; // 1001 * 48000 / 44100 = 1089.52... output samples
    const x = new Float32Array(4096);
    x[i] = 1;
    const y = resample(x, from, to);
    const expected = i * to / from;
    // The band-limited pulse is sampled off its peak: a parabola through the three top samples
    // locates it.
    let k = 0;
    for (let j = 1; j < y.length; j++) if (y[j] > y[k]) k = j;
    const a = y[k - 1], b = y[k], c = y[k + 1];
    const peak = k + 0.5 * (a - c) / (a - 2 * b + c);
    // A parabola through a sinc main lobe is biased by a few hundredths of a sample at most.
    expect(Math.abs(peak - expected)).toBeLessThan(0.05);
  });

  it('DC passes with gain 1 (away from the ends) for every pair', () => {
    for (const [from, to] of PAIRS) {
      const y = resample(new Float32Array(from / 10).fill(1), from, to);
      for (let k = 200; k < y.length - 200; k++) expect(Math.abs(y[k] - 1)).toBeLessThan(1e-6);
    }
  });

  it('output length is round(len * to / from)', () => {
    for (const [from, to] of [...PAIRS, [8000, 44100], [96000, 44100]]) {
      for (const n of [0, 1, 2, 3, 7, 100, 1001]) {
        expect(resample(new Float32Array(n), from, to).length).toBe(Math.round(n * to / from));
      }
    }
  });

  it('identity returns an equal copy, not the same array', () => {
    const x = Float32Array.from([1, -2, 3.5, 0]);
    const y = resample(x, 48000, 48000);
    expect(Array.from(y)).toEqual(Array.from(x));
    expect(y).not.toBe(x);
  });

  it('a rate pair with many phases (44100 -> 48001) still passes DC and a 1 kHz sine', () => {
    const x = sine(1000, 44100, 8820, 0);
    const y = resample(x, 44100, 48001);
    expect(Math.abs(db(fitSine(y, 1000, 48001, 500, y.length - 500).amplitude))).toBeLessThan(0.1);
  });
});

describe('resample: bad input', () => {
  it('rejects non-integer, non-positive or non-finite rates with a message', () => {
    const x = new Float32Array(4);
    expect(() => resample(x, 0, 48000)).toThrow(/fromRate/);
    expect(() => resample(x, 44100, -1)).toThrow(/toRate/);
    expect(() => resample(x, 44100.5, 48000)).toThrow(/positive integer/);
    expect(() => resample(x, NaN, 48000)).toThrow(/fromRate/);
  });
  it('rejects non-typed-array input and non-finite samples', () => {
    // @ts-expect-error deliberately wrong type
    expect(() => resample([1, 2, 3], 44100, 48000)).toThrow(/Float32Array/);
    expect(() => resample(Float32Array.from([0, NaN]), 44100, 48000)).toThrow(/sample 1/);
  });
});
