import { describe, it, expect } from 'vitest';
import { loadWorklets } from '../../src/audio/worklets/loadWorklets.js';
import { createNfcNode } from '../../src/audio/worklets/nfcNode.js';
import { nfcSections } from '../../src/acoustics/nfc.js';
import { filterCascade, maxSecondDifference, maxAbs } from '../nfc/reference.js';

const FS = 48000;

async function render(signal, { maxDegree, refRadius, distance, automate }) {
  const ctx = new OfflineAudioContext(maxDegree + 1, signal.length, FS);
  await loadWorklets(ctx);
  const node = createNfcNode(ctx, { maxDegree, refRadius, distance });
  const buf = ctx.createBuffer(1, signal.length, FS);
  buf.copyToChannel(Float32Array.from(signal), 0);
  const src = new AudioBufferSourceNode(ctx, { buffer: buf });
  const merger = new ChannelMergerNode(ctx, { numberOfInputs: maxDegree + 1 });
  src.connect(node);
  for (let n = 0; n <= maxDegree; n++) node.connect(merger, n, n);
  merger.connect(ctx.destination);
  if (automate) automate(node.parameters.get('distance'));
  src.start(0);
  const out = await ctx.startRendering();
  return Array.from({ length: maxDegree + 1 }, (_, n) => out.getChannelData(n));
}

describe('walkthrough-nfc worklet in Chromium', () => {
  it('output 0 is the input; output n is the impulse response of nfcSections(n)', async () => {
    const maxDegree = 6, R = 1.2, r = 0.9; // clamp: 1.2 * 10^(-24/120) = 0.76 m
    const x = new Float64Array(4096);
    x[77] = 0.5;
    const y = await render(x, { maxDegree, refRadius: R, distance: r });
    for (let i = 0; i < x.length; i++) expect(y[0][i]).toBe(Math.fround(x[i]));
    for (let n = 1; n <= maxDegree; n++) {
      const ref = filterCascade(nfcSections(n, r, R, FS), x);
      let err = 0;
      for (let i = 0; i < x.length; i++) err = Math.max(err, Math.abs(y[n][i] - ref[i]));
      expect(err / maxAbs(ref), `degree ${n}`).toBeLessThan(1e-6);
    }
  });

  it('loadWorklets is idempotent per context', async () => {
    const ctx = new OfflineAudioContext(1, 128, FS);
    expect(loadWorklets(ctx)).toBe(loadWorklets(ctx));
    await loadWorklets(ctx);
  });

  it('a distance ramp gives no discontinuity (bounded second difference)', async () => {
    const maxDegree = 4, f = 300;
    const x = new Float64Array(FS);
    for (let i = 0; i < x.length; i++) x[i] = 0.25 * Math.sin(2 * Math.PI * f * i / FS);
    const y = await render(x, {
      maxDegree, refRadius: 1, distance: 3,
      automate: (p) => { p.setValueAtTime(3, 0.2); p.linearRampToValueAtTime(0.3, 0.8); },
    });
    // |second difference| of a slowly modulated sine <= A (2 pi f/fs)^2; 1.2 for the envelope.
    const sd = (2 * Math.PI * f / FS) ** 2;
    const start = Math.round(0.1 * FS), end = x.length - 64;
    for (let n = 1; n <= maxDegree; n++) {
      expect(maxSecondDifference(y[n], start, end), `degree ${n}`).toBeLessThan(1.2 * maxAbs(y[n], start, end) * sd);
    }
  });
});
