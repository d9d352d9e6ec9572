import { describe, it, expect } from 'vitest';
import { OfflineAudioContext, AudioWorkletNode } from 'node-web-audio-api';
import { loadWorklets } from '../../src/audio/worklets/loadWorklets.js';
import { createNfcNode } from '../../src/audio/worklets/nfcNode.js';
import { nfcSections } from '../../src/acoustics/nfc.js';
import { filterCascade, maxSecondDifference, maxAbs } from './reference.js';

const FS = 48000;

/** Render `signal` through a walkthrough-nfc node; returns one Float32Array per output. */
async function render(signal, { maxDegree, refRadius, distance, automate }) {
  const ctx = new OfflineAudioContext(maxDegree + 1, signal.length, FS);
  await loadWorklets(ctx);
  const node = createNfcNode(ctx, { maxDegree, refRadius, distance }, AudioWorkletNode);
  const buf = ctx.createBuffer(1, signal.length, FS);
  buf.copyToChannel(Float32Array.from(signal), 0);
  const src = ctx.createBufferSource();
  src.buffer = buf;
  const merger = ctx.createChannelMerger(maxDegree + 1);
  src.connect(node);
  for (let n = 0; n <= maxDegree; n++) node.connect(merger, n, n);
  merger.connect(ctx.destination);
  if (automate) automate(node.parameters.get('distance'));
  src.start(0);
  const out = await ctx.startRendering();
  return Array.from({ length: maxDegree + 1 }, (_, n) => out.getChannelData(n));
}

describe('walkthrough-nfc worklet in node-web-audio-api', () => {
  it('output 0 is the input; output n is the impulse response of nfcSections(n)', async () => {
    const maxDegree = 5, R = 1.5, r = 1; // above the clamp, 1.5 * 10^(-24/100) = 0.86 m
    const x = new Float64Array(4096);
    x[100] = 0.5;
    const y = await render(x, { maxDegree, refRadius: R, distance: r });
    for (let i = 0; i < x.length; i++) expect(y[0][i]).toBe(Math.fround(x[i]));
    for (let n = 1; n <= maxDegree; n++) {
      const ref = filterCascade(nfcSections(n, r, R, FS), x);
      const peak = maxAbs(ref);
      let err = 0;
      for (let i = 0; i < x.length; i++) err = Math.max(err, Math.abs(y[n][i] - ref[i]));
      // float32 output of a float64 filter
      expect(err / peak, `degree ${n}`).toBeLessThan(1e-6);
    }
  });

  it('loadWorklets is idempotent per context', async () => {
    const ctx = new OfflineAudioContext(1, 128, FS);
    const a = loadWorklets(ctx), b = loadWorklets(ctx);
    expect(a).toBe(b);
    await a;
  });

  it('a distance ramp from 3 m to the clamp gives no discontinuity (an abrupt jump, as a control, does)', async () => {
    const maxDegree = 4, R = 1, f = 300, seconds = 1;
    const x = new Float64Array(FS * seconds);
    for (let i = 0; i < x.length; i++) x[i] = 0.25 * Math.sin(2 * Math.PI * f * i / FS);
    const ramp = await render(x, {
      maxDegree, refRadius: R, distance: 3,
      automate: (p) => { p.setValueAtTime(3, 0.2); p.linearRampToValueAtTime(0.3, 0.8); },
    });
    const jump = await render(x, {
      maxDegree, refRadius: R, distance: 3,
      automate: (p) => { p.setValueAtTime(0.3, 0.5); },
    });
    // A sine of amplitude A has |second difference| <= A (2 pi f / fs)^2; the amplitude here
    // changes slowly, so the bound uses the largest amplitude reached; 1.2 allows for the slow
    // envelope's own contribution. A click adds a step on top.
    const sd = (2 * Math.PI * f / FS) ** 2;
    const start = Math.round(0.1 * FS), end = x.length - 64;
    for (let n = 1; n <= maxDegree; n++) {
      const rampBound = 1.2 * maxAbs(ramp[n], start, end) * sd;
      expect(maxSecondDifference(ramp[n], start, end), `ramp degree ${n}`).toBeLessThan(rampBound);
    }
    // Control: the measurement sees the small step (about -56 dB of the signal) that an
    // instantaneous 3 m -> 0.5 m change makes in the first-degree output.
    const jumpBound = 1.2 * maxAbs(jump[1], start, end) * sd;
    expect(maxSecondDifference(jump[1], start, end)).toBeGreaterThan(2 * jumpBound);
  });
});
