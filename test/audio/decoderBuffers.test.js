import { describe, it, expect } from 'vitest';
import { OfflineAudioContext } from 'node-web-audio-api';
import { decoderBuffers } from '../../src/audio/decoderBuffers.js';

// A filter's frequency response at f is Σ h[n]·e^{−j2πfn/fs}: at DC the sum of its taps. The same
// filter at another rate must keep that sum, not its tap values.
describe('decoderBuffers: filters at another rate keep their frequency response', () => {
  const smooth = (rate) => {
    // A Gaussian low-pass of 0.25 ms width centred at 2 ms, unit DC gain at any rate: far below
    // every Nyquist here, so resampling changes nothing but the sampling.
    const n = Math.round(0.004 * rate);
    const g = Float32Array.from({ length: n }, (_, i) => Math.exp(-0.5 * (((i / rate) - 0.002) / 0.00025) ** 2));
    const s = g.reduce((a, b) => a + b, 0);
    return g.map((v) => v / s);
  };
  for (const [from, to] of [[48000, 96000], [44100, 48000], [48000, 22050]]) {
    it(`${from} → ${to} Hz: DC gain 1 stays 1, the buffer is at the context rate`, () => {
      const ctx = new OfflineAudioContext({ numberOfChannels: 2, length: 128, sampleRate: to });
      const h = smooth(from);
      const [buffer] = decoderBuffers(ctx, { type: '3D', order: 0, channels: 1, sampleRate: from, length: h.length, left: [h], right: [h.map((v) => 0.5 * v)], method: 'vls', maxRE: false });
      expect(buffer.sampleRate).toBe(to);
      const dc = (c) => buffer.getChannelData(c).reduce((a, b) => a + b, 0);
      expect(dc(0)).toBeCloseTo(1, 4);
      expect(dc(1)).toBeCloseTo(0.5, 4);
    });
  }
  it('passes filters already at the context rate through untouched', () => {
    const ctx = new OfflineAudioContext({ numberOfChannels: 2, length: 128, sampleRate: 48000 });
    const h = Float32Array.from([0, 0.25, 1, -0.5]);
    const [buffer] = decoderBuffers(ctx, { type: '3D', order: 0, channels: 1, sampleRate: 48000, length: 4, left: [h], right: [h], method: 'vls', maxRE: false });
    expect(Array.from(buffer.getChannelData(0))).toEqual([0, 0.25, 1, -0.5]);
  });
});
