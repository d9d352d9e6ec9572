import { describe, it, expect } from 'vitest';
import { renderWalk } from '../../src/audio/renderWalk.js';
import { loadWorklets } from '../../src/audio/worklets/loadWorklets.js';
import { WorkletEncoder } from '../../src/audio/encoderWorklet.js';
import { encoderFactory } from '../../src/audio/encoderNode.js';
import { NodeRegistry } from '../../src/audio/nodeRegistry.js';
import { sceneOf, mono, planOf } from '../audio/helpers/scenes.js';
import { decoderFor } from '../audio/helpers/engineKit.js';

const RATE = 48000;
const maxAbs = (x) => x.reduce((m, v) => Math.max(m, Math.abs(v)), 0);
const maxDiff = (a, b) => a.reduce((m, v, i) => Math.max(m, Math.abs(v - b[i])), 0);

function noise(n, seed) {
  const x = new Float32Array(n);
  let s = seed >>> 0;
  for (let i = 0; i < n; i++) { s = (Math.imul(s, 1664525) + 1013904223) >>> 0; x[i] = (s / 2 ** 32) * 2 - 1; }
  return x;
}

async function render(objects, settings, poses, duration, hoa = false) {
  const plan = planOf(sceneOf(objects), settings);
  return renderWalk({
    OfflineAudioContext, AudioWorkletNode, sampleRate: RATE, plan, refRadius: 1.5, poses, duration, hoa,
    decoder: decoderFor(plan.settings.type, plan.settings.order), prepare: loadWorklets,
    loadBuffers: async (ctx) => plan.buffers.map((_, i) => {
      const b = ctx.createBuffer(1, RATE, RATE);
      b.getChannelData(0).set(noise(RATE, 5 + i));
      return b;
    }),
  });
}

describe('walkthrough-encoder worklet in Chromium', () => {
  const objects = [
    mono({ name: 'a', position: { x: 2, y: 7, z: 1.2 } }),
    mono({ name: 'b', position: { x: 8, y: 3, z: 2.5 }, file: 'b.wav' }),
  ];

  it('equals the GainNode encoder for a still and for a walking listener', async () => {
    const still = [{ t: 0, x: 4, y: 5, z: 1.6, yaw: 120, pitch: 10 }];
    const walk = [{ t: 0, x: 3, y: 2, z: 1.6, yaw: 90 }, { t: 0.3, x: 6, y: 6, z: 1.6, yaw: 200 }];
    for (const [poses, s] of [[still, { type: '3D', order: 4, imageOrder: 1 }], [walk, { type: '2D', order: 9, imageOrder: 1 }]]) {
      const nodes = await render(objects, { ...s, encoder: 'nodes' }, poses, 0.3);
      const worklet = await render(objects, { ...s, encoder: 'worklet' }, poses, 0.3);
      expect(worklet.nodeCounts.encoderWorklets).toBe(1);
      expect(maxAbs(nodes.left)).toBeGreaterThan(0.05);
      expect(maxDiff(nodes.left, worklet.left), `${s.type} left`).toBeLessThan(1e-5);
      expect(maxDiff(nodes.right, worklet.right), `${s.type} right`).toBeLessThan(1e-5);
    }
  });

  it('runs NFC inside the worklet: no NFC node, a walk towards an NFC source equals the NFC node + GainNodes', async () => {
    // From 2.5 m to 0.47 m of the source (into the boost clamp at 0.6 m), turning: the distance
    // changes every tick, so the filters are recomputed per quantum in both encoders.
    const near = [mono({ name: 'n', position: { x: 4.2, y: 5.4, z: 1.9 }, NFC: 1 }), objects[1]];
    const walk = [{ t: 0, x: 6.6, y: 4.6, z: 1.6, yaw: 150 }, { t: 0.35, x: 4.5, y: 5.2, z: 1.6, yaw: 210 }];
    const s = { type: '3D', order: 3, imageOrder: 0 };
    const nodes = await render(near, { ...s, nfc: true, encoder: 'nodes' }, walk, 0.35, true);
    const worklet = await render(near, { ...s, nfc: true, encoder: 'worklet' }, walk, 0.35, true);
    const plain = await render(near, { ...s, nfc: false, encoder: 'worklet' }, walk, 0.35, true);
    expect(nodes.nodeCounts.nfc).toBe(1);
    expect(worklet.nodeCounts.nfc ?? 0).toBe(0);
    let nfcEffect = 0;
    for (let c = 0; c < 16; c++) {
      expect(maxAbs(nodes.hoa[c]), `ACN ${c}`).toBeGreaterThan(1e-3);
      expect(maxDiff(nodes.hoa[c], worklet.hoa[c]), `ACN ${c}`).toBeLessThan(1e-5);
      nfcEffect = Math.max(nfcEffect, maxDiff(worklet.hoa[c], plain.hoa[c]));
    }
    // NFC changes the stream far more than the bound: the comparison can fail.
    expect(nfcEffect).toBeGreaterThan(1e-2);
    expect(maxDiff(nodes.left, worklet.left)).toBeLessThan(1e-5);
    expect(maxDiff(nodes.right, worklet.right)).toBeLessThan(1e-5);
  });

  it('40 paths over two mergers: output c = sum of lane x gain, and a ramp is a straight line', async () => {
    const degrees = [0, 1, 1, 1];
    const paths = Array.from({ length: 40 }, () => ({ nfc: false }));
    const ctx = new OfflineAudioContext(4, 2048, RATE);
    await loadWorklets(ctx);
    const out = ctx.createChannelMerger(4);
    out.connect(ctx.destination);
    const buses = degrees.map((_, c) => { const g = ctx.createGain(); g.connect(out, 0, c); return g; });
    const enc = new WorkletEncoder(ctx, new NodeRegistry(), paths, degrees, buses, encoderFactory(ctx, AudioWorkletNode));
    const lane = (i) => 0.01 * (i + 1);
    const sh = (i, c) => Math.sin(0.9 * i + 1.1 * c);
    paths.forEach((_, i) => {
      const s = new ConstantSourceNode(ctx, { offset: lane(i) });
      s.start(0);
      enc.connectPath(i, s);
      enc.writePath(i, degrees.map((_, c) => sh(i, c)), 0.8);
    });
    enc.commit(0, 0);
    // Then path 0's W gain ramps from sh(0,0) to sh(0,0) + 2 between frames 480 and 1440.
    enc.writePath(0, degrees.map((_, c) => sh(0, c) + (c === 0 ? 2 : 0)), 0.8);
    enc.commit(0.01, 0.02);
    await enc.sync(); // the gains travel by message: render only once they have arrived
    const rendered = await ctx.startRendering();
    degrees.forEach((n, c) => {
      let expected = 0;
      paths.forEach((_, i) => { expected += (n > 0 ? sh(i, c) * 0.8 : sh(i, c)) * lane(i); });
      expect(rendered.getChannelData(c)[300], `channel ${c}`).toBeCloseTo(expected, 5);
      if (c === 0) {
        const y = rendered.getChannelData(0);
        for (const f of [480, 700, 960, 1200, 1439]) expect(y[f]).toBeCloseTo(expected + 2 * lane(0) * (f - 480) / 960, 5);
        expect(y[2000]).toBeCloseTo(expected + 2 * lane(0), 5);
      }
    });
  });
});
