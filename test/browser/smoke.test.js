import { describe, it, expect } from 'vitest';

describe('Chromium renders Web Audio offline', () => {
  it('a DC source through a 0.5 gain gives 0.5', async () => {
    const ctx = new OfflineAudioContext(1, 1024, 48000);
    const src = new ConstantSourceNode(ctx, { offset: 1 });
    const g = new GainNode(ctx, { gain: 0.5 });
    src.connect(g).connect(ctx.destination);
    src.start();
    const buf = await ctx.startRendering();
    expect(buf.getChannelData(0)[512]).toBeCloseTo(0.5, 6);
  });
});
