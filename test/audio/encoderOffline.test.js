import { describe, it, expect } from 'vitest';
import { OfflineAudioContext, AudioWorkletNode } from 'node-web-audio-api';
import { renderWalk } from '../../src/audio/renderWalk.js';
import { loadWorklets } from '../../src/audio/worklets/loadWorklets.js';
import { sceneOf, mono, planOf } from './helpers/scenes.js';
import { decoderFor } from './helpers/engineKit.js';

const RATE = 48000;

/** Deterministic noise (LCG), the same for both renders. */
function noise(n, seed) {
  const x = new Float32Array(n);
  let s = seed >>> 0;
  for (let i = 0; i < n; i++) { s = (Math.imul(s, 1664525) + 1013904223) >>> 0; x[i] = (s / 2 ** 32) * 2 - 1; }
  return x;
}

async function render(objects, settings, poses, duration, hoa = false) {
  const plan = planOf(sceneOf(objects), settings);
  const out = await renderWalk({
    OfflineAudioContext, AudioWorkletNode, sampleRate: RATE, plan, refRadius: 1.5, hoa,
    decoder: decoderFor(plan.settings.type, plan.settings.order), poses, duration,
    prepare: loadWorklets,
    loadBuffers: async (ctx) => plan.buffers.map((b, i) => {
      const buffer = ctx.createBuffer(b.channels, RATE, RATE);
      for (let c = 0; c < b.channels; c++) buffer.getChannelData(c).set(noise(RATE, 17 + 7 * i + c));
      return buffer;
    }),
  });
  return { ...out, plan };
}

const maxAbs = (x) => x.reduce((m, v) => Math.max(m, Math.abs(v)), 0);
const maxDiff = (a, b) => a.reduce((m, v, i) => Math.max(m, Math.abs(v - b[i])), 0);

describe('encoder worklet against GainNode encoders (node-web-audio-api)', () => {
  const objects = [
    mono({ name: 'a', position: { x: 2, y: 7, z: 1.2 } }),
    mono({ name: 'b', position: { x: 8, y: 3, z: 2.5 }, file: 'b.wav' }),
  ];

  it('static scene, 3D order 3 with images: the same binaural and HOA output within 1e-5', async () => {
    const still = [{ t: 0, x: 4, y: 5, z: 1.6, yaw: 120, pitch: 10 }];
    const s = { type: '3D', order: 3, imageOrder: 1 };
    const nodes = await render(objects, { ...s, encoder: 'nodes' }, still, 0.25, true);
    const worklet = await render(objects, { ...s, encoder: 'worklet' }, still, 0.25, true);
    expect(worklet.nodeCounts.encoderWorklets).toBe(1);
    expect(worklet.nodeCounts.encoderGains ?? 0).toBe(0);
    expect(nodes.nodeCounts.encoderGains).toBe(14 * 16);
    const peak = maxAbs(nodes.left);
    expect(peak).toBeGreaterThan(0.05);
    expect(maxDiff(nodes.left, worklet.left)).toBeLessThan(1e-5);
    expect(maxDiff(nodes.right, worklet.right)).toBeLessThan(1e-5);
    for (let c = 0; c < 16; c++) expect(maxDiff(nodes.hoa[c], worklet.hoa[c]), `ACN ${c}`).toBeLessThan(1e-5);
  });

  it('moving and turning listener, 2D order 7: the same output within a small bound', async () => {
    const walk = [{ t: 0, x: 3, y: 2, z: 1.6, yaw: 90 }, { t: 0.4, x: 6, y: 6, z: 1.6, yaw: 200 }];
    const s = { type: '2D', order: 7, imageOrder: 1 };
    const nodes = await render(objects, { ...s, encoder: 'nodes' }, walk, 0.4);
    const worklet = await render(objects, { ...s, encoder: 'worklet' }, walk, 0.4);
    expect(maxAbs(nodes.left)).toBeGreaterThan(0.05);
    // Both follow the same piecewise-linear gain trajectories; only float32 rounding differs.
    expect(maxDiff(nodes.left, worklet.left)).toBeLessThan(1e-5);
    expect(maxDiff(nodes.right, worklet.right)).toBeLessThan(1e-5);
  });

  it('NFC path: degree-n channels take NFC output n in both modes (same HOA stream)', async () => {
    const near = [mono({ name: 'n', position: { x: 4.2, y: 5.4, z: 1.9 }, NFC: 1 }), objects[1]];
    const still = [{ t: 0, x: 5, y: 5, z: 1.6, yaw: 60 }];
    const s = { type: '3D', order: 2, imageOrder: 0, nfc: true };
    const nodes = await render(near, { ...s, encoder: 'nodes' }, still, 0.15, true);
    const worklet = await render(near, { ...s, encoder: 'worklet' }, still, 0.15, true);
    // The worklet filters the NFC lane itself: no NFC node, one lane per path, one merger.
    expect(nodes.nodeCounts.nfc).toBe(1);
    expect(worklet.nodeCounts.nfc ?? 0).toBe(0);
    expect(worklet.nodeCounts.encoderMergers).toBe(1);
    // node-web-audio-api runs a worklet's first quanta before its parameters apply: skip them.
    const from = 2400;
    for (let c = 0; c < 9; c++) {
      const a = nodes.hoa[c].subarray(from), b = worklet.hoa[c].subarray(from);
      expect(maxAbs(a), `ACN ${c}`).toBeGreaterThan(1e-3);
      expect(maxDiff(a, b), `ACN ${c}`).toBeLessThan(1e-5);
    }
  });

  it('NFC inside the worklet, walking listener, 3D order 3: no NFC node, the same output within 1e-5', async () => {
    // The listener walks from 2.5 m to 0.47 m of the NFC source and turns: the NFC distance ramps
    // every tick, down into the boost clamp (R·10^(-24/60) = 0.6 m), so the worklet's filters are
    // recomputed per quantum while their state carries over. The source sits above ear height: at
    // elevation 0 ACN 6's gain would stay exactly constant for ticks, where the worklet's one
    // timeline and per-GainNode timelines differ by design (docs/engine.md), not by NFC.
    const src = { x: 4.2, y: 5.4, z: 1.9 };
    const near = [mono({ name: 'n', position: src, NFC: 1 }), objects[1]];
    const walk = [{ t: 0, x: 6.6, y: 4.6, z: 1.6, yaw: 150 }, { t: 0.35, x: 4.5, y: 5.2, z: 1.6, yaw: 210 }];
    const s = { type: '3D', order: 3, imageOrder: 0 };
    const nodes = await render(near, { ...s, nfc: true, encoder: 'nodes' }, walk, 0.35, true);
    const worklet = await render(near, { ...s, nfc: true, encoder: 'worklet' }, walk, 0.35, true);
    const plain = await render(near, { ...s, nfc: false, encoder: 'nodes' }, walk, 0.35, true);
    expect(nodes.nodeCounts.nfc).toBe(1);
    expect(worklet.nodeCounts.nfc ?? 0).toBe(0);
    expect(worklet.nodeCounts.encoderWorklets).toBe(1);
    // node-web-audio-api applies the NFC node's distance only after its first quanta.
    const from = 2400;
    const tail = (x) => x.subarray(from);
    let nfcEffect = 0;
    for (let c = 0; c < 16; c++) {
      const a = tail(nodes.hoa[c]), b = tail(worklet.hoa[c]);
      expect(maxAbs(a), `ACN ${c}`).toBeGreaterThan(1e-3);
      expect(maxDiff(a, b), `ACN ${c}`).toBeLessThan(1e-5);
      nfcEffect = Math.max(nfcEffect, maxDiff(a, tail(plain.hoa[c])));
    }
    // The comparison is sensitive: NFC itself changes the stream by far more than the bound.
    expect(nfcEffect).toBeGreaterThan(1e-2);
    expect(maxDiff(tail(nodes.left), tail(worklet.left))).toBeLessThan(1e-5);
    expect(maxDiff(tail(nodes.right), tail(worklet.right))).toBeLessThan(1e-5);
  });
});
