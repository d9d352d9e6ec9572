import { describe, it, expect } from 'vitest';
import { planOf, graphTestScene } from './helpers/scenes.js';
import { decoderFor, fakeBuffersFor, fakeEngine } from './helpers/engineKit.js';
import { FakeContext } from './fakeContext.js';
import { WalkEngine } from '../../src/audio/engine.js';
import { nodeCounts } from '../../src/plan/nodeCounts.js';
import { makeRenderPlan } from '../../src/plan/renderPlan.js';


const scene = graphTestScene();
const kinds = (engine) => { const c = engine.nodeCounts(); delete c.total; return c; };
const planKinds = (plan) => Object.fromEntries(Object.entries(plan.counts).filter(([k, v]) => k !== 'total' && v > 0));
const W = { encoder: 'worklet' };

describe('engine graph with the encoder worklet', () => {
  for (const settings of [
    { type: '3D', order: 0, imageOrder: 0, nfc: false },
    { type: '3D', order: 1, imageOrder: 1, nfc: true },
    { type: '3D', order: 4, imageOrder: 0, nfc: true },
    { type: '2D', order: 5, imageOrder: 2, nfc: false },
    { type: 'mixed', order: 3, imageOrder: 1, nfc: true },
  ]) {
    it(`builds exactly the plan's node counts for ${settings.type} order ${settings.order}, images ${settings.imageOrder}, NFC ${settings.nfc}`, () => {
      const plan = planOf(scene, { ...settings, ...W });
      const { ctx, engine } = fakeEngine(plan);
      expect(kinds(engine)).toEqual(planKinds(plan));
      expect(ctx.nodes.length - 1).toBe(plan.counts.total);
    });
  }

  it('counts by hand: 3D order 4, first-order images, NFC on one object', () => {
    const plan = planOf(scene, { type: '3D', order: 4, imageOrder: 1, nfc: true, ...W });
    // 6 speakers x 7 paths = 42, one lane each (object a's 7 NFC paths too, filtered inside the
    // worklet): mergers of 32 and 10. No encoder GainNodes and no NFC nodes at all.
    expect(plan.paths.length).toBe(42);
    expect(plan.paths.filter((p) => p.nfc).length).toBe(7);
    expect(plan.counts.encoderGains).toBe(0);
    expect(plan.counts.nfc).toBe(0);
    expect(plan.counts.encoderMergers).toBe(2);
    expect(plan.counts.encoderWorklets).toBe(1);
    const nodes = nodeCounts({ buffers: plan.buffers, paths: plan.paths, type: '3D', order: 4, channels: 25 });
    expect(nodes.nfc).toBe(7);
    expect(nodes.total - plan.counts.total).toBe(42 * 25 + 7 - 2 - 1);
    const { ctx } = fakeEngine(plan);
    expect(ctx.nodes.filter((n) => n.name === 'walkthrough-nfc').length).toBe(0);
    const worklet = ctx.nodes.find((n) => n.name === 'walkthrough-encoder');
    expect(worklet.options.numberOfInputs).toBe(2);
    expect(worklet.options.numberOfOutputs).toBe(25);
    expect(worklet.options.channelCount).toBe(32);
    expect(worklet.options.channelCountMode).toBe('explicit');
    expect(worklet.options.channelInterpretation).toBe('discrete');
    expect(ctx.nodes.filter((n) => n.kind === 'merger').map((m) => m.inputs).sort()).toEqual([10, 32]);
  });

  it('gives an NFC path one lane and tells the worklet which lanes to filter, with what radius', () => {
    const plan = planOf(scene, { type: '3D', order: 2, imageOrder: 0, nfc: true, ...W });
    const { ctx } = fakeEngine(plan);
    const enc = ctx.nodes.find((n) => n.name === 'walkthrough-encoder');
    expect(ctx.nodes.find((n) => n.name === 'walkthrough-nfc')).toBeUndefined();
    const { laneChannels, nfc } = enc.options.processorOptions;
    // Every path, NFC or not, is one lane into all 9 channels.
    expect(laneChannels.length).toBe(plan.paths.length);
    for (const l of laneChannels) expect(l).toEqual([0, 1, 2, 3, 4, 5, 6, 7, 8]);
    const nfcPaths = plan.paths.flatMap((p, i) => (p.nfc ? [i] : []));
    expect(nfcPaths.length).toBe(1);
    expect(nfc.lanes).toEqual(nfcPaths);
    expect(nfc.degrees).toEqual([0, 1, 1, 1, 2, 2, 2, 2, 2]);
    expect(nfc.refRadius).toBe(1.5);
    // The path's delay -> gain chain ends in its merger input, with nothing in between.
    const merger = ctx.nodes.find((n) => n.kind === 'merger');
    const into = ctx.nodes.filter((n) => n.connections && n.connections.some((c) => c.dest === merger && c.input === nfcPaths[0]));
    expect(into.length).toBe(1);
    expect(into[0].kind).toBe('gain');
    expect(enc.connections.map((c) => c.output).sort((a, b) => a - b)).toEqual([0, 1, 2, 3, 4, 5, 6, 7, 8]);
  });

  it('sends only finite frames and gains, also for NaN poses, and ramps within 20 ms of a tick', () => {
    const plan = planOf(scene, { type: '3D', order: 3, imageOrder: 1, nfc: true, ...W });
    const { ctx, engine } = fakeEngine(plan);
    engine.start(0);
    for (let k = 1; k <= 20; k++) {
      ctx.currentTime = k * 0.01;
      engine.setPose({ x: k % 3 ? 5 + 0.1 * k : NaN, y: 5, z: 1.6, yaw: k % 4 ? 0.1 * k : Infinity, pitch: NaN, roll: 0 });
      engine.tick();
    }
    const points = ctx.messages.filter((m) => m.msg.type === 'points');
    expect(points.length).toBeGreaterThan(10);
    for (const { msg } of points) {
      // Per point: paths x 16 gains, then one NFC distance per NFC path.
      expect(msg.values.length).toBe(msg.frames.length * (plan.paths.length * 16 + plan.paths.filter((p) => p.nfc).length));
      expect(msg.values.every(Number.isFinite)).toBe(true);
      expect(msg.frames.every(Number.isFinite)).toBe(true);
    }
    // The last tick at 0.2 s: its ramp ends 20 ms later, at frame 0.22 x 48000.
    expect(points.at(-1).msg.frames.at(-1)).toBeCloseTo(0.22 * 48000, 6);
    expect(ctx.valueWrites.length).toBe(0);
    expect(ctx.nonFinite).toEqual([]);
  });

  it('leaves the node count unchanged after 100 switches, also between encoder modes, and stops every old worklet', () => {
    const plans = [
      planOf(scene, { type: '3D', order: 1, ...W }), planOf(scene, { type: '3D', order: 3, imageOrder: 1, encoder: 'nodes' }),
      planOf(scene, { type: '2D', order: 7, nfc: true, ...W }), planOf(scene, { type: '3D', order: 1, imageOrder: 2, nfc: true, ...W }),
      planOf(scene, { type: '3D', order: 1, imageOrder: 2, nfc: true, encoder: 'nodes' }),
    ];
    const { ctx, engine } = fakeEngine(plans[0]);
    engine.start(0);
    let t = 0;
    for (let k = 1; k <= 100; k++) {
      const plan = plans[k % plans.length];
      ctx.currentTime = (t += 0.03);
      engine.setPlan(plan, { decoder: decoderFor(plan.settings.type, plan.settings.order) });
      engine.tick();
    }
    ctx.currentTime = t + 1;
    expect(engine.tick()).toBe(false);
    const final = plans[100 % plans.length];
    expect(kinds(engine)).toEqual(planKinds(final));
    const wired = [...ctx.connectedNodes()].filter((n) => n.kind !== 'destination');
    expect(wired.length).toBe(final.counts.total);
    const encoders = ctx.nodes.filter((n) => n.name === 'walkthrough-encoder');
    const stopped = new Set(ctx.messages.filter((m) => m.msg.type === 'dispose').map((m) => m.node));
    // Every encoder worklet but the live one was told to stop.
    const live = encoders.filter((n) => !stopped.has(n));
    expect(encoders.length).toBeGreaterThan(40);
    expect(live.length).toBe(final.settings.encoder === 'worklet' ? 1 : 0);
  });

  it('takes the encoder from the settings, checks it, and defaults to nodes where there is no AudioWorkletNode', () => {
    expect(planOf(scene, {}).settings.encoder).toBe(typeof globalThis.AudioWorkletNode === 'function' ? 'worklet' : 'nodes');
    expect(planOf(scene, W).settings.encoder).toBe('worklet');
    expect(() => makeRenderPlan(scene, /** @type {any} */ ({ type: '3D', order: 1, imageOrder: 0, nfc: false, encoder: 'gpu' })))
      .toThrow(/settings.encoder must be 'worklet' or 'nodes', got "gpu"/);
    expect(() => nodeCounts(/** @type {any} */ ({ buffers: [], paths: [], type: '3D', order: 1, channels: 4, encoder: 'x' }))).toThrow(/encoder must be/);
    // A worklet plan without a worklet class is refused with the fix in the message.
    const ctx = new FakeContext();
    const plan = planOf(scene, W);
    expect(() => new WalkEngine(/** @type {any} */ (ctx), { plan, buffers: fakeBuffersFor(ctx, plan), decoder: decoderFor('3D', 1) }))
      .toThrow(/encoder 'worklet' needs the context's AudioWorkletNode class/);
  });
});
