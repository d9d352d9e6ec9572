import { describe, it, expect } from 'vitest';
import * as sac from 'standardized-audio-context';
import { renderWalk } from '../../src/audio/renderWalk.js';
import { WalkEngine } from '../../src/audio/engine.js';
import { loadWorklets } from '../../src/audio/worklets/loadWorklets.js';
import { sceneOf, mono, planOf } from '../audio/helpers/scenes.js';
import { decoderFor } from '../audio/helpers/engineKit.js';

const RATE = 48000;
const energy = (x) => x.reduce((s, v) => s + v * v, 0);

// Chromium's own OfflineAudioContext and standardized-audio-context's wrapper around it: the
// engine builds every node from the context it is given, so both must work.
// standardized-audio-context re-evaluates worklet modules from their source, which breaks ES module
// imports inside processors: with it the engine runs its GainNode encoder and no NFC.
const implementations = {
  native: { OfflineAudioContext: globalThis.OfflineAudioContext, AudioWorkletNode: globalThis.AudioWorkletNode, encoder: 'worklet' },
  'standardized-audio-context': { OfflineAudioContext: sac.OfflineAudioContext, AudioWorkletNode: sac.AudioWorkletNode, encoder: 'nodes' },
};

async function render({ encoder, ...impl }, objects, settings, poses, duration) {
  const plan = planOf(sceneOf(objects), { encoder, ...settings });
  return renderWalk({
    ...impl, sampleRate: RATE, plan, decoder: decoderFor(plan.settings.type, plan.settings.order), poses, duration, refRadius: 1.5,
    prepare: encoder === 'worklet' ? loadWorklets : undefined,
    loadBuffers: async (ctx) => plan.buffers.map(() => {
      const b = ctx.createBuffer(1, RATE, RATE);
      b.getChannelData(0)[0] = 1;
      return b;
    }),
  });
}

describe('engine in Chromium', () => {
  for (const [name, impl] of Object.entries(implementations)) {
    it(`${name}: a click 3.43 m to the left arrives after 10 ms, louder in the left ear; turning 180 deg swaps the ears`, async () => {
      const src = mono({ position: { x: 5 - 3.43, y: 5, z: 1.6 } });
      const facing = await render(impl, [src], { type: '3D', order: 3, imageOrder: 0 }, [{ t: 0, x: 5, y: 5, z: 1.6, yaw: 90 }], 0.05);
      const turned = await render(impl, [src], { type: '3D', order: 3, imageOrder: 0 }, [{ t: 0, x: 5, y: 5, z: 1.6, yaw: 270 }], 0.05);
      expect(energy(facing.left)).toBeGreaterThan(4 * energy(facing.right));
      expect(energy(turned.right)).toBeGreaterThan(4 * energy(turned.left));
      const first = facing.left.findIndex((v) => Math.abs(v) > 1e-3);
      expect(first).toBeGreaterThanOrEqual(480);
      expect(first).toBeLessThan(480 + 64);
    });
  }

  it('native: a walk with NFC worklets and image sources renders finite audio', async () => {
    const out = await render(implementations.native, [mono({ position: { x: 5, y: 6, z: 1.6 }, NFC: 1 })],
      { type: '3D', order: 2, imageOrder: 1, nfc: true },
      [{ t: 0, x: 5, y: 4, z: 1.6, yaw: 90 }, { t: 0.3, x: 5, y: 5.8, z: 1.6, yaw: 150 }], 0.3);
    // The 7 NFC paths are filtered inside the encoder worklet: no NFC nodes.
    expect(out.nodeCounts.nfc ?? 0).toBe(0);
    expect(out.left.every(Number.isFinite) && out.right.every(Number.isFinite)).toBe(true);
    expect(energy(out.left)).toBeGreaterThan(0);
  });

  it('real-time context: 20 order and image switches while running leave the node count unchanged', async () => {
    const ctx = new AudioContext({ sampleRate: RATE });
    const scene = sceneOf([mono({ position: { x: 5, y: 7, z: 1.6 } })]);
    const plans = [planOf(scene, { type: '3D', order: 1 }), planOf(scene, { type: '3D', order: 2, imageOrder: 1 })];
    const buffer = ctx.createBuffer(1, RATE, RATE);
    buffer.getChannelData(0).fill(0.01);
    await loadWorklets(ctx);
    const engine = new WalkEngine(ctx, { plan: plans[0], buffers: [buffer], decoder: decoderFor('3D', 1), volume: 0 });
    engine.start();
    for (let k = 1; k <= 20; k++) {
      const plan = plans[k % 2];
      engine.setPlan(plan, { decoder: decoderFor(plan.settings.type, plan.settings.order) });
      engine.tick();
    }
    // Wait on the audio clock (not the wall clock) until the last fade and its lead are over.
    const until = ctx.currentTime + 0.4;
    while (ctx.currentTime < until) await new Promise((r) => setTimeout(r, 20));
    expect(engine.tick()).toBe(false);
    const counts = engine.nodeCounts();
    expect(counts.total).toBe(plans[0].counts.total);
    engine.dispose();
    expect(engine.nodeCounts().total).toBe(0);
    await ctx.close();
  });
});
