import { describe, it, expect } from 'vitest';
import { OfflineAudioContext } from 'node-web-audio-api';

describe('node-web-audio-api renders in Node', () => {
  it('a 1 kHz oscillator has the RMS of a sine, 1/sqrt(2)', async () => {
    const fs = 48000;
    const ctx = new OfflineAudioContext(1, fs, fs);
    const osc = ctx.createOscillator();
    osc.frequency.value = 1000;
    osc.connect(ctx.destination);
    osc.start();
    const buf = await ctx.startRendering();
    const x = buf.getChannelData(0);
    let s = 0;
    for (const v of x) s += v * v;
    expect(Math.sqrt(s / x.length)).toBeCloseTo(Math.SQRT1_2, 3);
  });
});
