import { describe, it, expect } from 'vitest';
import { OfflineAudioContext, AudioWorkletNode } from 'node-web-audio-api';
import { loadWorklets } from '../../src/audio/worklets/loadWorklets.js';
import { WorkletEncoder } from '../../src/audio/encoderWorklet.js';
import { encoderFactory } from '../../src/audio/encoderNode.js';
import { SmoothParam } from '../../src/audio/smoothParam.js';
import { NodeRegistry } from '../../src/audio/nodeRegistry.js';

const RATE = 48000;

/**
 * An encoder worklet on its own: lane sources are ConstantSourceNodes, the C outputs go to
 * destination channels. `drive(encoder, ctx)` stages and commits gains before rendering.
 */
async function renderEncoder({ paths, degrees, lane, frames = 2048, drive, extra, nfc = null }) {
  const C = degrees.length;
  // One spare channel at the end, for a reference graph (extra).
  const ctx = new OfflineAudioContext({ numberOfChannels: C + 1, length: frames, sampleRate: RATE });
  await loadWorklets(ctx);
  const registry = new NodeRegistry();
  const out = ctx.createChannelMerger(C + 1);
  out.connect(ctx.destination);
  const buses = Array.from({ length: C }, (_, c) => { const g = ctx.createGain(); g.connect(out, 0, c); return g; });
  const encoder = new WorkletEncoder(ctx, registry, paths, degrees, buses, encoderFactory(ctx, AudioWorkletNode, nfc));
  const constant = (v) => { const s = ctx.createConstantSource(); s.offset.value = v; s.start(0); return s; };
  paths.forEach((_, i) => encoder.connectPath(i, constant(lane(i))));
  drive(encoder, ctx);
  if (extra) extra(ctx, out, C);
  await encoder.sync(); // the gains travel by message: render only once they have arrived
  const rendered = await ctx.startRendering();
  return { out: Array.from({ length: C + 1 }, (_, c) => rendered.getChannelData(c)), registry };
}

describe('encoder worklet processor (node-web-audio-api)', () => {
  it('40 paths over two mergers, plain and NFC lanes: output c = sum of lane x gain x NFC DC gain', async () => {
    const degrees = [0, 1, 1, 1, 2, 2, 2, 2, 2]; // 3D order 2
    const paths = Array.from({ length: 40 }, (_, i) => ({ nfc: i % 9 === 4 }));
    const lane = (i) => 0.01 * (i + 1);
    const sh = (i, c) => Math.cos(1.3 * i + 0.7 * c);
    const near = (i) => 0.5 + i / 80;
    const R = 1.5, r = (i) => 0.9 + i / 100;
    const { out, registry } = await renderEncoder({
      paths, degrees, lane, frames: 4096, nfc: { refRadius: R },
      drive: (enc) => {
        paths.forEach((_, i) => enc.writePath(i, degrees.map((_, c) => sh(i, c)), near(i), r(i)));
        enc.commit(0, 0);
      },
    });
    // One lane per path, NFC or not: mergers of 32 and 8, and no NFC node.
    expect(registry.counts()).toEqual({ encoderMergers: 2, encoderWorklets: 1 });
    degrees.forEach((n, c) => {
      let expected = 0;
      paths.forEach((p, i) => {
        const g = n > 0 ? sh(i, c) * near(i) : sh(i, c);
        // Daniel's NFC filter F_n(r)/F_n(R) tends to (R/r)^n at DC: a constant lane settles there
        // (its slowest pole, c/R = 229 rad/s, has decayed by e^-19 at 4000 frames).
        expected += g * lane(i) * (p.nfc ? (R / r(i)) ** n : 1);
      });
      for (const f of [4000, 4095]) expect(out[c][f], `channel ${c} frame ${f}`).toBeCloseTo(expected, 5);
    });
    // The degree-0 channel is never filtered: exact from the first sample.
    let w = 0;
    paths.forEach((_, i) => { w += sh(i, 0) * lane(i); });
    expect(out[0][0]).toBeCloseTo(w, 6);
  });

  it('NFC distance: NaN keeps the last one, a distance under the boost limit is held at it', async () => {
    const R = 1.5;
    const run = (drive) => renderEncoder({ paths: [{ nfc: true }], degrees: [0, 1, 1, 1], lane: () => 1, frames: 4096, nfc: { refRadius: R }, drive });
    const kept = await run((enc) => {
      enc.writePath(0, [1, 1, 0, 0], 1, 1);
      enc.commit(0, 0);
      enc.writePath(0, [1, 1, 0, 0], 1, NaN);
      enc.commit(0.01, 0.001);
      // Straight to the processor: a point whose distance entry (after the 4 gains) is NaN.
      enc.node.port.postMessage({ type: 'points', frames: Float64Array.from([600]), steps: Uint8Array.from([1]), values: Float32Array.from([1, 1, 0, 0, NaN]) });
    });
    // Degree 1 at DC: R/r with the last valid r = 1 m.
    expect(kept.out[1][4000]).toBeCloseTo(R / 1, 5);
    expect(kept.out[0][4000]).toBeCloseTo(1, 6);
    const clamped = await run((enc) => { enc.writePath(0, [1, 1, 0, 0], 1, 0.05); enc.commit(0, 0); });
    // 24 dB is the largest boost: the degree-1 DC gain R/r stops at 10^(24/20).
    expect(clamped.out[1][4000]).toBeCloseTo(10 ** (24 / 20), 4);
    expect(clamped.out[1].every(Number.isFinite)).toBe(true);
  });

  it('a step target over a ramp is a straight line, sample for sample like a GainNode ramp', async () => {
    const ramps = [[0.2, 0, 0], [1, 0.01, 0.02], [0.5, 0.02, 0.02], [-0.3, 0.05, 0.005]]; // value, time, duration
    const { out } = await renderEncoder({
      paths: [{ nfc: false }], degrees: [0], lane: () => 1, frames: 3072,
      drive: (enc) => {
        for (const [v, t, d] of ramps) { enc.writePath(0, [v], 1); enc.commit(t, d); }
      },
      extra: (ctx, out, spare) => {
        // The GainNode the worklet replaces, driven by the same SmoothParam rules.
        const gainNode = ctx.createGain();
        gainNode.connect(out, 0, spare);
        const p = new SmoothParam(gainNode.gain, 0);
        for (const [v, t, d] of ramps) { if (d > 0) p.rampTo(v, t, d); else p.jumpTo(v, t); }
        const one = ctx.createConstantSource(); one.start(0); one.connect(gainNode);
      },
    });
    // The expected trajectory by hand, from AudioParam's rules: jump to 0.2 at 0; held, pinned at
    // 10 ms (480) and ramped to 1 at 30 ms (1440); the 20 ms tick continues from there to 0.5 at
    // 40 ms (1920); held, pinned at 50 ms (2400), to -0.3 at 55 ms (2640).
    const knots = [[0, 0.2], [480, 0.2], [1440, 1], [1920, 0.5], [2400, 0.5], [2640, -0.3]];
    const expected = (f) => {
      if (f >= 2640) return -0.3;
      let k = 0;
      while (knots[k + 1][0] <= f) k++;
      const [f0, v0] = knots[k], [f1, v1] = knots[k + 1];
      return v0 + ((v1 - v0) * (f - f0)) / (f1 - f0);
    };
    let worst = 0, worstGainNode = 0, apart = 0;
    for (let f = 0; f < 3072; f++) {
      worst = Math.max(worst, Math.abs(out[0][f] - expected(f)));
      worstGainNode = Math.max(worstGainNode, Math.abs(out[1][f] - expected(f)));
      apart = Math.max(apart, Math.abs(out[0][f] - out[1][f]));
    }
    expect(worst).toBeLessThan(1e-6);
    // The reference itself follows the hand-made line, so the comparison means something.
    expect(worstGainNode).toBeLessThan(1e-6);
    expect(apart).toBeLessThan(1e-6);
  });

  it('ignores NaN and infinite targets: each gain keeps its last value', async () => {
    const { out } = await renderEncoder({
      paths: [{ nfc: false }], degrees: [0, 1, 1, 1], lane: () => 1, frames: 1024,
      drive: (enc) => {
        enc.writePath(0, [0.5, 0.25, 0.125, 1], 1);
        enc.commit(0, 0);
        // Through the ramp scheduler: NaN in the staged gains keeps the old value.
        enc.writePath(0, [NaN, 0.75, Infinity, 1], 1);
        enc.commit(0.005, 0.001);
        // Straight to the processor: a message with NaN targets, which it must reject itself.
        const pairs = 4;
        const values = new Float32Array(pairs).fill(NaN);
        values[3] = 2; // channel 3 of path 0
        enc.node.port.postMessage({ type: 'points', frames: Float64Array.from([600]), steps: Uint8Array.from([1]), values });
      },
    });
    expect(out[0][100]).toBeCloseTo(0.5, 6);
    expect(out[0][1000]).toBeCloseTo(0.5, 6);
    expect(out[1][1000]).toBeCloseTo(0.75, 6);
    expect(out[2][1000]).toBeCloseTo(0.125, 6);
    expect(out[3][599]).toBeCloseTo(1, 6);
    expect(out[3][1000]).toBeCloseTo(2, 6);
    expect(out.every((ch) => ch.every(Number.isFinite))).toBe(true);
  });

  it('flushes denormals: a 1e-39 lane gives exact zeros, a 1e-12 lane still passes', async () => {
    const { out } = await renderEncoder({
      paths: [{ nfc: false }, { nfc: false }], degrees: [0, 1, 1, 1], lane: (i) => (i === 0 ? 1e-39 : 1e-12), frames: 512,
      drive: (enc) => {
        enc.writePath(0, [1, 0.5, 0, 0], 1);
        enc.writePath(1, [0, 0, 1, 0], 1);
        enc.commit(0, 0);
      },
    });
    expect(out[0].every((v) => v === 0)).toBe(true);
    expect(out[1].every((v) => v === 0)).toBe(true);
    expect(out[2][300]).toBeCloseTo(1e-12, 18);
    expect(out[2][300]).not.toBe(0);
  });

  it('says what is missing when the worklet cannot be built', async () => {
    const ctx = new OfflineAudioContext({ numberOfChannels: 1, length: 128, sampleRate: RATE });
    const layout = { channels: 1, laneChannels: [[0]], mergerSizes: [1] };
    expect(() => encoderFactory(ctx, undefined)(/** @type {any} */ (layout))).toThrow(/needs the context's AudioWorkletNode class/);
    expect(() => encoderFactory(ctx, AudioWorkletNode)(/** @type {any} */ (layout))).toThrow(/loadWorklets/);
    // NFC lanes without a reference radius: the factory names what to pass.
    const nfcLayout = { ...layout, nfcLanes: [0], degrees: [0] };
    expect(() => encoderFactory(ctx, AudioWorkletNode)(/** @type {any} */ (nfcLayout))).toThrow(/needs the NFC reference radius/);
    expect(() => encoderFactory(ctx, AudioWorkletNode, { refRadius: -1 })(/** @type {any} */ (nfcLayout))).toThrow(/refRadius/);
  });
});
