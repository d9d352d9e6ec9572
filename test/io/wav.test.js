import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import { encodeWav, encodeWavReport, decodeWav } from '../../src/io/wav.js';

const fixture = (name) => new Uint8Array(readFileSync(new URL(`./fixtures/${name}`, import.meta.url)));

// Little-endian byte helpers, written independently of the encoder.
const le16 = (v) => [v & 0xff, (v >>> 8) & 0xff];
const le32 = (v) => [v & 0xff, (v >>> 8) & 0xff, (v >>> 16) & 0xff, (v >>> 24) & 0xff];
const ascii = (s) => [...s].map((ch) => ch.charCodeAt(0));
const PCM_GUID = [0x01, 0x00, 0x00, 0x00, 0x00, 0x00, 0x10, 0x00, 0x80, 0x00, 0x00, 0xaa, 0x00, 0x38, 0x9b, 0x71];
const FLOAT_GUID = [0x03, ...PCM_GUID.slice(1)];

function sine(n, f, fs, amp, phase = 0) {
  const x = new Float32Array(n);
  for (let i = 0; i < n; i++) x[i] = amp * Math.sin(2 * Math.PI * f * i / fs + phase);
  return x;
}

function maxAbsDiff(a, b) {
  let m = 0;
  for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i] - b[i]));
  return m;
}

describe('encodeWav header, byte by byte against the RIFF/WAVE spec', () => {
  it('pcm16 mono: 44-byte canonical header', () => {
    const bytes = encodeWav([new Float32Array(3)], 48000);
    const expected = [
      ...ascii('RIFF'), ...le32(36 + 6), ...ascii('WAVE'),
      ...ascii('fmt '), ...le32(16), ...le16(1), ...le16(1), ...le32(48000), ...le32(96000), ...le16(2), ...le16(16),
      ...ascii('data'), ...le32(6),
    ];
    expect([...bytes.slice(0, 44)]).toEqual(expected);
    expect(bytes.length).toBe(44 + 6);
  });

  it('pcm24 stereo: plain PCM, 6-byte frames, odd data padded to even', () => {
    const bytes = encodeWav([new Float32Array(1), new Float32Array(1)], 44100, { format: 'pcm24' });
    const expected = [
      ...ascii('RIFF'), ...le32(36 + 6), ...ascii('WAVE'),
      ...ascii('fmt '), ...le32(16), ...le16(1), ...le16(2), ...le32(44100), ...le32(44100 * 6), ...le16(6), ...le16(24),
      ...ascii('data'), ...le32(6),
    ];
    expect([...bytes.slice(0, 44)]).toEqual(expected);
    const mono = encodeWav([new Float32Array(1)], 8000, { format: 'pcm24' });
    // 3 data bytes + 1 pad byte; the RIFF size counts the pad, the data size does not.
    expect(mono.length).toBe(44 + 4);
    expect([...mono.slice(4, 8)]).toEqual(le32(36 + 4));
    expect([...mono.slice(40, 44)]).toEqual(le32(3));
  });

  it('pcm16 with 4 channels: WAVE_FORMAT_EXTENSIBLE, mask 0, PCM GUID', () => {
    const frames = 5;
    const bytes = encodeWav([0, 1, 2, 3].map(() => new Float32Array(frames)), 48000);
    const expected = [
      ...ascii('RIFF'), ...le32(4 + 48 + 8 + 40), ...ascii('WAVE'),
      ...ascii('fmt '), ...le32(40), ...le16(0xfffe), ...le16(4), ...le32(48000), ...le32(48000 * 8), ...le16(8), ...le16(16),
      ...le16(22), ...le16(16), ...le32(0), ...PCM_GUID,
      ...ascii('data'), ...le32(40),
    ];
    expect([...bytes.slice(0, 68)]).toEqual(expected);
    expect(bytes.length).toBe(68 + 40);
  });

  it('float32 stereo: EXTENSIBLE with the IEEE-float GUID, FL|FR mask and a fact chunk', () => {
    const frames = 7;
    const bytes = encodeWav([new Float32Array(frames), new Float32Array(frames)], 96000, { format: 'float32' });
    const expected = [
      ...ascii('RIFF'), ...le32(4 + 48 + 12 + 8 + 56), ...ascii('WAVE'),
      ...ascii('fmt '), ...le32(40), ...le16(0xfffe), ...le16(2), ...le32(96000), ...le32(96000 * 8), ...le16(8), ...le16(32),
      ...le16(22), ...le16(32), ...le32(3), ...FLOAT_GUID,
      ...ascii('fact'), ...le32(4), ...le32(frames),
      ...ascii('data'), ...le32(56),
    ];
    expect([...bytes.slice(0, 80)]).toEqual(expected);
    expect(bytes.length).toBe(80 + 56);
  });

  it('samples are interleaved frame by frame, little-endian two\'s complement', () => {
    const bytes = encodeWav([Float32Array.of(0.5, -1), Float32Array.of(-0.5, 1 / 32768)], 8000);
    // 0.5 -> 16384, -0.5 -> -16384, -1 -> -32768, 1/32768 -> 1
    expect([...bytes.slice(44)]).toEqual([...le16(16384), ...le16(-16384 & 0xffff), ...le16(0x8000), ...le16(1)]);
    const b24 = encodeWav([Float32Array.of(-1 / 8388608, 0.25)], 8000, { format: 'pcm24' });
    expect([...b24.slice(44, 50)]).toEqual([0xff, 0xff, 0xff, 0x00, 0x00, 0x20]);
  });
});

describe('round trip within the quantisation step', () => {
  const fs = 48000;
  const n = 4801;
  const signals = [sine(n, 997, fs, 0.9), sine(n, 3001, fs, 0.3, 1), sine(n, 50, fs, 0.999, 2)];

  it.each([
    ['pcm16', 2 ** -15],
    ['pcm24', 2 ** -23],
  ])('%s: error <= half a step (step = 2^-(bits-1))', (format, step) => {
    const back = decodeWav(encodeWav(signals, fs, { format }));
    expect(back.sampleRate).toBe(fs);
    expect(back.channels).toHaveLength(3);
    for (let c = 0; c < 3; c++) {
      expect(back.channels[c]).toHaveLength(n);
      expect(maxAbsDiff(back.channels[c], signals[c])).toBeLessThanOrEqual(step / 2 + 1e-12);
    }
  });

  it('float32 is bit-exact, including values beyond +-1', () => {
    const loud = Float32Array.of(1.5, -3.25, 1e-30, -0);
    const back = decodeWav(encodeWav([loud], 44100, { format: 'float32' }));
    expect([...back.channels[0]]).toEqual([...loud]);
  });

  it('pcm16 codes k/32768 come back exactly', () => {
    const x = Float32Array.from([-32768, -1, 0, 1, 12345, 32767], (k) => k / 32768);
    expect([...decodeWav(encodeWav([x], 8000)).channels[0]]).toEqual([...x]);
  });
});

describe('clipping and non-finite samples', () => {
  it('clips PCM to the integer range and counts it', () => {
    const r = encodeWavReport([Float32Array.of(2, -2, 1, -1, 0.5)], 8000);
    expect(r.clipped).toBe(3); // 2, -2, and +1 (32768 is not a 16-bit code)
    expect([...decodeWav(r.bytes).channels[0]]).toEqual([32767 / 32768, -1, 32767 / 32768, -1, 0.5]);
  });

  it('writes NaN and +-Infinity as 0 and counts them, for PCM and float', () => {
    for (const format of /** @type {const} */ (['pcm16', 'pcm24', 'float32'])) {
      const r = encodeWavReport([Float32Array.of(NaN, 0.25, Infinity, -Infinity)], 8000, { format });
      expect(r.nonFinite).toBe(3);
      expect([...decodeWav(r.bytes).channels[0]]).toEqual([0, 0.25, 0, 0]);
    }
  });
});

describe('files written by sox decode to what sox was told to synthesise', () => {
  // Made with: sox -R -D -n -r <fs> -b <bits> [-e ...] -c <n> <file> synth 0.01 sine <f1> [sine <f2> ...] vol 0.5
  // sox's sine starts at phase 0: x[i] = 0.5 sin(2 pi f i / fs). -D: no dither, so rounding only.
  // All at 48 kHz: at 44.1 kHz sox 14.4.2's sine drifts from that formula by ~5e-3 (measured).
  const cases = [
    ['sine1k-pcm16-mono.wav', 48000, [1000], 2 ** -15],
    ['sine-pcm24-stereo.wav', 48000, [440, 880], 2 ** -23],
    ['sine-pcm32-stereo.wav', 48000, [440, 880], 2 ** -31],
    ['sine-float32-quad.wav', 48000, [250, 500, 750, 1000], 2 ** -24],
    ['sine-float64-mono.wav', 48000, [1000], 2 ** -30],
  ];
  it.each(cases)('%s', (name, fs, freqs, step) => {
    const { sampleRate, channels } = decodeWav(fixture(name));
    expect(sampleRate).toBe(fs);
    expect(channels).toHaveLength(freqs.length);
    const frames = Math.round(0.01 * fs);
    freqs.forEach((f, c) => {
      expect(channels[c]).toHaveLength(frames);
      // Allowed: one output step, sox's internal 32-bit fixed point, and the float32 storage of the
      // decoded and the reference values (half an ulp each at |x| <= 0.5).
      const want = sine(frames, f, fs, 0.5);
      expect(maxAbsDiff(channels[c], want)).toBeLessThanOrEqual(step + 2 ** -31 + 2 ** -25);
    });
  });
});

describe('bad input gives clear errors', () => {
  it('encodeWav refuses malformed arguments', () => {
    expect(() => encodeWav([], 48000)).toThrow(/non-empty array/);
    expect(() => encodeWav([new Float32Array(2), new Float32Array(3)], 48000)).toThrow(/channel 1 has 3 samples/);
    expect(() => encodeWav([new Float32Array(2)], 0)).toThrow(/sampleRate/);
    expect(() => encodeWav([new Float32Array(2)], 44100.5)).toThrow(/sampleRate/);
    expect(() => encodeWav([new Float32Array(2)], NaN)).toThrow(/sampleRate/);
    // @ts-expect-error: deliberately wrong format
    expect(() => encodeWav([new Float32Array(2)], 48000, { format: 'mp3' })).toThrow(/format must be/);
    // @ts-expect-error: deliberately wrong channel type
    expect(() => encodeWav([[0, 1]], 48000)).toThrow(/channel 0 is not a Float32Array/);
  });

  it('decodeWav names what is wrong', () => {
    expect(() => decodeWav(new Uint8Array(4))).toThrow(/too short/);
    expect(() => decodeWav(new TextEncoder().encode('OggS............'))).toThrow(/not a WAV file/);
    expect(() => decodeWav(fixture('sine-pcm8-mono.wav'))).toThrow(/8-bit PCM is not supported/);
    const riffx = encodeWav([new Float32Array(2)], 8000);
    riffx.set(ascii('RIFX'), 0);
    expect(() => decodeWav(riffx)).toThrow(/big-endian/);
    const alaw = encodeWav([new Float32Array(2)], 8000);
    alaw[20] = 6; // WAVE_FORMAT_ALAW
    expect(() => decodeWav(alaw)).toThrow(/format tag 0x0006/);
    const noData = encodeWav([new Float32Array(2)], 8000).slice(0, 36);
    expect(() => decodeWav(noData)).toThrow(/no "data" chunk/);
    // @ts-expect-error: deliberately wrong input type
    expect(() => decodeWav('RIFF')).toThrow(/Uint8Array or ArrayBuffer/);
  });

  it('reads a truncated data chunk up to its last whole frame, and skips unknown chunks', () => {
    const x = Float32Array.of(0.25, -0.5, 0.75);
    const full = encodeWav([x], 8000);
    expect([...decodeWav(full.slice(0, 44 + 5)).channels[0]]).toEqual([0.25, -0.5]);
    // Insert a 3-byte LIST chunk (padded to 4) between fmt and data.
    const list = [...ascii('LIST'), ...le32(3), 1, 2, 3, 0];
    const withList = Uint8Array.from([...full.slice(0, 36), ...list, ...full.slice(36)]);
    expect([...decodeWav(withList).channels[0]]).toEqual([...x]);
  });
});
