import { describe, it, expect } from 'vitest';
import { createHash } from 'node:crypto';
import { readFileSync } from 'node:fs';
import { createRng } from '../../scripts/synth/prng.js';
import { midiToHz, noteToMidi } from '../../scripts/synth/pitch.js';
import { DEMO_LOOP, addCircular, crossfadeLoop, loopFrames } from '../../scripts/synth/loop.js';
import { pluckNote } from '../../scripts/synth/pluck.js';
import { SOURCES, renderSource } from '../../scripts/synth/sources.js';
import { encodeWav } from '../../src/io/wav.js';

const manifest = JSON.parse(readFileSync(new URL('../../scenes/sounds/manifest.json', import.meta.url), 'utf8'));
// The voice needs espeak-ng at build time; every other source is pure JavaScript.
const PURE = Object.keys(SOURCES).filter((name) => !SOURCES[name].external);

function fft(re, im) {
  const n = re.length;
  for (let i = 1, j = 0; i < n; i++) {
    let bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) { [re[i], re[j]] = [re[j], re[i]]; [im[i], im[j]] = [im[j], im[i]]; }
  }
  for (let len = 2; len <= n; len <<= 1) {
    const ang = -2 * Math.PI / len;
    for (let i = 0; i < n; i += len) {
      for (let k = 0; k < len / 2; k++) {
        const wr = Math.cos(ang * k);
        const wi = Math.sin(ang * k);
        const a = i + k;
        const b = a + len / 2;
        const xr = re[b] * wr - im[b] * wi;
        const xi = re[b] * wi + im[b] * wr;
        re[b] = re[a] - xr; im[b] = im[a] - xi;
        re[a] += xr; im[a] += xi;
      }
    }
  }
}

// Frequency of the strongest spectral line between lo and hi Hz (Hann window, 2^18 points ≈ 5.5 s:
// 0.18 Hz bins).
function strongestHz(x, fs, lo = 0, hi = fs / 2) {
  const n = 1 << 18;
  const re = new Float64Array(n);
  const im = new Float64Array(n);
  for (let i = 0; i < n; i++) re[i] = x[i] * (0.5 - 0.5 * Math.cos(2 * Math.PI * i / n));
  fft(re, im);
  const k0 = Math.max(1, Math.ceil(lo * n / fs));
  const k1 = Math.min(n / 2 - 1, Math.floor(hi * n / fs));
  let best = k0;
  for (let k = k0; k <= k1; k++) if (re[k] ** 2 + im[k] ** 2 > re[best] ** 2 + im[best] ** 2) best = k;
  return best * fs / n;
}

describe('seeded PRNG', () => {
  it('is reproducible and seed-dependent', () => {
    const a = createRng(42);
    const b = createRng(42);
    const c = createRng(43);
    const seqA = Array.from({ length: 100 }, () => a.uint32());
    expect(Array.from({ length: 100 }, () => b.uint32())).toEqual(seqA);
    expect(Array.from({ length: 100 }, () => c.uint32())).not.toEqual(seqA);
  });

  it('uniform has the mean 1/2 and variance 1/12 of U[0,1); normal has mean 0, variance 1', () => {
    const rng = createRng(7);
    const n = 200000;
    let s = 0; let s2 = 0; let lo = 1; let hi = 0;
    for (let i = 0; i < n; i++) { const u = rng.uniform(); s += u; s2 += u * u; lo = Math.min(lo, u); hi = Math.max(hi, u); }
    expect(lo).toBeGreaterThanOrEqual(0);
    expect(hi).toBeLessThan(1);
    // Standard error of the mean: sqrt(1/12/n) = 6.5e-4; allow 5 of them.
    expect(s / n).toBeCloseTo(0.5, 2);
    expect(Math.abs(s / n - 0.5)).toBeLessThan(5 * Math.sqrt(1 / 12 / n));
    expect(s2 / n - (s / n) ** 2).toBeCloseTo(1 / 12, 3);
    let g = 0; let g2 = 0;
    for (let i = 0; i < n; i++) { const z = rng.normal(); g += z; g2 += z * z; }
    expect(Math.abs(g / n)).toBeLessThan(5 / Math.sqrt(n));
    expect(g2 / n).toBeCloseTo(1, 1);
  });

  it('rejects a non-numeric seed', () => {
    expect(() => createRng(NaN)).toThrow(/seed must be a finite number/);
  });
});

describe('pitch', () => {
  it('A4 = 440 Hz, an octave doubles, C4 = MIDI 60', () => {
    expect(midiToHz(69)).toBe(440);
    expect(midiToHz(81)).toBeCloseTo(880, 10);
    expect(noteToMidi('C4')).toBe(60);
    expect(noteToMidi('A4')).toBe(69);
    expect(noteToMidi('Bb1')).toBe(noteToMidi('A#1'));
    expect(() => noteToMidi('H2')).toThrow(/not a note name/);
  });
});

describe('Karplus–Strong is in tune', () => {
  it.each(['A3', 'E4', 'C5', 'A5'])('%s: the fundamental lies within 3 cents of equal temperament', (name) => {
    const f = midiToHz(noteToMidi(name));
    const fs = 48000;
    const x = pluckNote(f, 6, fs, createRng(1), { t60: 8 });
    // Search half an octave either side: a string tuned to fs/integer would land tens of cents off.
    const got = strongestHz(x, fs, f / Math.SQRT2, f * Math.SQRT2);
    expect(Math.abs(1200 * Math.log2(got / f))).toBeLessThan(3);
  });
});

describe('loops', () => {
  it('addCircular wraps a tail round to the start without losing a sample', () => {
    const out = new Float64Array(10);
    addCircular(out, [1, 2, 3, 4], 8, 2);
    expect([...out]).toEqual([6, 8, 0, 0, 0, 0, 0, 0, 2, 4]);
  });

  it('crossfadeLoop: a sine cut at an arbitrary point loops without a step larger than its own', () => {
    const fs = 48000;
    const n = 10000;
    const fade = 480;
    const f = 437.3; // not a whole number of cycles in n samples
    const x = Float64Array.from({ length: n + fade }, (_, i) => Math.sin(2 * Math.PI * f * i / fs));
    const maxStep = 2 * Math.sin(Math.PI * f / fs); // largest |x[i+1] - x[i]| of a unit sine
    const cut = Math.abs(x[0] - x[n - 1]);
    expect(cut).toBeGreaterThan(3 * maxStep); // the plain cut would click
    const y = crossfadeLoop(x, fade);
    expect(y).toHaveLength(n);
    expect(Math.abs(y[0] - y[n - 1])).toBeLessThanOrEqual(maxStep * 1.01);
  });

  it('every source lasts 4 bars of 4/4 at 120 BPM (8 s), tempo-aligned', () => {
    const expected = 4 * 4 * (60 / 120) * 48000;
    expect(loopFrames(DEMO_LOOP)).toBe(expected);
    for (const name of PURE) expect(renderSource(name)).toHaveLength(expected);
  });

  it('tonal sources sit in distinct, ordered registers', () => {
    // Lowest and highest note each part plays (scripts/synth/progression.js, flute.js). The strongest
    // line must be a note or its octave, and the parts' strongest lines must rise bass -> flute.
    const registers = { bass: ['F1', 'C3'], organ: ['F2', 'E4'], guitar: ['F3', 'C5'], flute: ['C5', 'C6'] };
    let previous = 0;
    for (const [name, [low, high]] of Object.entries(registers)) {
      const hz = strongestHz(renderSource(name), DEMO_LOOP.sampleRate);
      expect(hz, name).toBeGreaterThanOrEqual(0.99 * midiToHz(noteToMidi(low)));
      expect(hz, name).toBeLessThanOrEqual(2.01 * midiToHz(noteToMidi(high)));
      expect(hz, name).toBeGreaterThan(previous);
      previous = hz;
    }
  });

  it('synthesis is bit-reproducible: the 16-bit WAVs hash to what make-scenes recorded', () => {
    for (const name of PURE) {
      const wav = encodeWav([Float32Array.from(renderSource(name))], DEMO_LOOP.sampleRate, { format: 'pcm16' });
      const sha = createHash('sha256').update(wav).digest('hex');
      expect(sha, name).toBe(manifest.files[`sounds/${name}.ogg`].wavSha256);
    }
  });
});
