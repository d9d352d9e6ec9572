import { describe, it, expect } from 'vitest';
import { sceneOf, mono, planOf, graphTestScene } from './helpers/scenes.js';
import { fakeEngine, decoderFor } from './helpers/engineKit.js';
import { FakeContext } from './fakeContext.js';
import { WalkEngine } from '../../src/audio/engine.js';

const scene = graphTestScene();

const settingsGrid = [
  { type: '3D', order: 0, imageOrder: 0, nfc: false },
  { type: '3D', order: 1, imageOrder: 1, nfc: true },
  { type: '3D', order: 4, imageOrder: 0, nfc: true },
  { type: '2D', order: 5, imageOrder: 2, nfc: false },
  { type: 'mixed', order: 3, imageOrder: 1, nfc: true },
];

/** live nodes per kind of the engine's registry, without the total */
const kinds = (engine) => { const c = engine.nodeCounts(); delete c.total; return c; };
const planKinds = (plan) => Object.fromEntries(Object.entries(plan.counts).filter(([k, v]) => k !== 'total' && v > 0));

describe('engine graph on a recording context', () => {
  for (const settings of settingsGrid) {
    it(`builds exactly the plan's node counts for ${settings.type} order ${settings.order}, images ${settings.imageOrder}, NFC ${settings.nfc}`, () => {
      const plan = planOf(scene, settings);
      const { ctx, engine } = fakeEngine(plan);
      expect(kinds(engine)).toEqual(planKinds(plan));
      // Every node that exists on the context was registered (the destination is the context's own).
      expect(ctx.nodes.length - 1).toBe(plan.counts.total);
    });
  }

  it('sets normalize = false before every convolver buffer, with stereo buffers at the context rate', () => {
    const { ctx } = fakeEngine(planOf(scene, { type: '3D', order: 2 }));
    const convolvers = ctx.nodes.filter((n) => n.kind === 'convolver');
    expect(convolvers.length).toBe(9);
    for (const c of convolvers) {
      expect(c.log).toEqual(['normalize=false', 'buffer']);
      expect(c.buffer.numberOfChannels).toBe(2);
      expect(c.buffer.sampleRate).toBe(ctx.sampleRate);
    }
  });

  it('feeds every delay line from exactly one source output, splitting only multi-channel files', () => {
    const plan = planOf(scene, { imageOrder: 1 });
    const { ctx } = fakeEngine(plan);
    const delays = ctx.nodes.filter((n) => n.kind === 'delay');
    for (const d of delays) {
      const incoming = ctx.nodes.flatMap((n) => n.connections.filter((c) => c.dest === d).map((c) => ({ from: n, ...c })));
      expect(incoming.length).toBe(1);
      expect(['bufferSource', 'splitter']).toContain(incoming[0].from.kind);
      expect(d.maxDelayTime).toBe(plan.maxDelay);
    }
    const splitters = ctx.nodes.filter((n) => n.kind === 'splitter');
    expect(splitters.length).toBe(1);
    // The four capsules use outputs 0..3 of the splitter (channelMapping 1..4), 7 paths each (direct + 6 walls).
    const outputs = splitters[0].connections.map((c) => c.output).sort();
    expect(new Set(outputs)).toEqual(new Set([0, 1, 2, 3]));
    expect(outputs.length).toBe(4 * 7);
    for (const s of ctx.nodes.filter((n) => n.kind === 'bufferSource')) expect(s.loop).toBe(true);
  });

  it('gives reflections a Butterworth low-pass at the plan cut-off and direct paths none', () => {
    const plan = planOf(scene, { imageOrder: 2 });
    const { ctx } = fakeEngine(plan);
    const biquads = ctx.nodes.filter((n) => n.kind === 'biquad');
    expect(biquads.length).toBe(plan.paths.filter((p) => p.order > 0).length);
    const cutoffs = new Set(plan.paths.filter((p) => p.order > 0).map((p) => p.lowpassHz));
    for (const b of biquads) {
      expect(b.type).toBe('lowpass');
      expect(cutoffs.has(b.frequency.last)).toBe(true);
      // Web Audio's low-pass Q is in dB; Butterworth is Q = 1/sqrt(2).
      expect(10 ** (b.Q.last / 20)).toBeCloseTo(Math.SQRT1_2, 12);
    }
  });

  it('builds NFC nodes with one output per degree and routes degree-n channels from output n', () => {
    const plan = planOf(scene, { type: '3D', order: 2, nfc: true });
    const { ctx } = fakeEngine(plan);
    const worklets = ctx.nodes.filter((n) => n.kind === 'worklet');
    expect(worklets.length).toBe(1);
    const w = worklets[0];
    expect(w.name).toBe('walkthrough-nfc');
    expect(w.options.numberOfOutputs).toBe(3);
    expect(w.options.outputChannelCount).toEqual([1, 1, 1]);
    expect(w.options.processorOptions).toEqual({ maxDegree: 2, refRadius: 1.5 });
    // 9 encoder gains: ACN 0 from output 0, ACN 1-3 from output 1, ACN 4-8 from output 2.
    const byOutput = [0, 0, 0];
    for (const c of w.connections) byOutput[c.output]++;
    expect(byOutput).toEqual([1, 3, 5]);
  });

  it('never writes .value and never schedules a non-finite value, also for NaN poses', () => {
    const plan = planOf(scene, { type: '3D', order: 3, imageOrder: 1, nfc: true });
    const { ctx, engine } = fakeEngine(plan);
    engine.start(0);
    for (let k = 1; k <= 20; k++) {
      ctx.currentTime = k * 0.01;
      engine.setPose({ x: k % 3 ? 5 + 0.1 * k : NaN, y: 5, z: 1.6, yaw: k % 4 ? 0.1 * k : Infinity, pitch: NaN, roll: 0 });
      engine.tick();
    }
    engine.setPose(/** @type {any} */ ({ x: '3', y: null }));
    engine.tick();
    expect(ctx.valueWrites.length).toBe(0);
    expect(ctx.nonFinite).toEqual([]);
  });

  it('keeps every ramp within 20 ms of its tick', () => {
    const plan = planOf(scene, { type: '3D', order: 1 });
    const { ctx, engine } = fakeEngine(plan);
    engine.start(0);
    const params = ctx.nodes.flatMap((n) => [n.gain, n.delayTime].filter(Boolean));
    const before = params.map((p) => p.events.length);
    ctx.currentTime = 1;
    engine.setPose({ x: 4, y: 4, z: 1.6, yaw: 1, pitch: 0.2, roll: 0.1 });
    engine.tick();
    let ramps = 0;
    params.forEach((p, i) => {
      for (const e of p.events.slice(before[i])) {
        expect(e.time).toBeGreaterThanOrEqual(1);
        expect(e.time).toBeLessThanOrEqual(1.02 + 1e-12);
        if (e.type === 'linear') ramps++;
      }
    });
    expect(ramps).toBeGreaterThan(10);
  });

  it('leaves the node count unchanged after 100 switches of order, image order, NFC and HRTF', () => {
    const plans = [
      planOf(scene, { type: '3D', order: 1 }), planOf(scene, { type: '3D', order: 3, imageOrder: 1 }),
      planOf(scene, { type: '2D', order: 7, nfc: true }), planOf(scene, { type: '3D', order: 1, imageOrder: 2, nfc: true }),
    ];
    const { ctx, engine } = fakeEngine(plans[0]);
    engine.start(0);
    let t = 0;
    for (let k = 1; k <= 100; k++) {
      const plan = plans[k % plans.length];
      ctx.currentTime = (t += 0.03);
      if (k % 10 === 5) engine.setDecoder(decoderFor(engine.plan.settings.type, engine.plan.settings.order, 'magls'));
      else engine.setPlan(plan, { decoder: decoderFor(plan.settings.type, plan.settings.order) });
      // Switches overlap: the next one comes before the last fade has ended.
      engine.tick();
    }
    ctx.currentTime = t + 1;
    expect(engine.tick()).toBe(false);
    const final = plans[100 % plans.length];
    expect(kinds(engine)).toEqual(planKinds(final));
    // Nothing left behind on the context either: only live registered nodes still have connections.
    const wired = [...ctx.connectedNodes()].filter((n) => n.kind !== 'destination');
    expect(wired.length).toBe(final.counts.total);
  });

  it('rejects bad input with clear messages', () => {
    const plan = planOf(scene);
    const { engine } = fakeEngine(plan);
    expect(() => engine.setVolume(NaN)).toThrow(/volume must be a finite number/);
    expect(() => engine.setVolume(-1)).toThrow(/volume/);
    expect(() => engine.setPlan(planOf(scene, { order: 2 }))).toThrow(/needs decoder filters/);
    expect(() => engine.setDecoder(decoderFor('3D', 2))).toThrow(/graph is 3D order 1/);
    expect(() => fakeEngine(plan, { buffers: [] })).toThrow(/3 audio file/);
    const ctx = new FakeContext();
    expect(() => new WalkEngine(/** @type {any} */ (ctx), /** @type {any} */ ({ plan: {} }))).toThrow(/RenderPlan/);
    expect(() => new WalkEngine(/** @type {any} */ ({}), /** @type {any} */ ({ plan }))).toThrow(/audio context/);
    expect(() => fakeEngine(plan, { rampTime: 0.5 })).toThrow(/rampTime must be in/);
  });

  it('encodes in world axes and rotates by the head: the graph gains equal the SH of the head-relative direction', () => {
    // One source, listener turned and tilted; read the last scheduled gain of every node and
    // multiply them along the graph: encoder gain x rotator gain, summed per rotator bus.
    const src = { x: 3, y: 8, z: 2.4 };
    const plan = planOf(sceneOf([mono({ position: src })]), { type: '3D', order: 1 });
    const { ctx, engine } = fakeEngine(plan);
    const yaw = 2.1, pitch = -0.4, roll = 0.3;
    const L = { x: 5.5, y: 4.5, z: 1.6 };
    ctx.currentTime = 0.5;
    engine.setPose({ ...L, yaw, pitch, roll });
    engine.tick();
    const d = [src.x - L.x, src.y - L.y, src.z - L.z];
    const r = Math.hypot(...d);
    // Head frame by hand: R_head = Rz(yaw) Ry(pitch) Rx(roll); head coordinates = R_head^T d.
    const Rz = [[Math.cos(yaw), -Math.sin(yaw), 0], [Math.sin(yaw), Math.cos(yaw), 0], [0, 0, 1]];
    const Ry = [[Math.cos(pitch), 0, Math.sin(pitch)], [0, 1, 0], [-Math.sin(pitch), 0, Math.cos(pitch)]];
    const Rx = [[1, 0, 0], [0, Math.cos(roll), -Math.sin(roll)], [0, Math.sin(roll), Math.cos(roll)]];
    const mul = (A, B) => A.map((row) => B[0].map((_, j) => row.reduce((s, a, k) => s + a * B[k][j], 0)));
    const R = mul(mul(Rz, Ry), Rx);
    const h = [0, 1, 2].map((j) => R[0][j] * d[0] + R[1][j] * d[1] + R[2][j] * d[2]).map((v) => v / r);
    // N3D first order, ACN: [1, sqrt3 y, sqrt3 z, sqrt3 x] of the unit head-relative vector.
    const expected = [1, Math.sqrt(3) * h[1], Math.sqrt(3) * h[2], Math.sqrt(3) * h[0]];

    const delay = ctx.nodes.find((n) => n.kind === 'delay');
    const pathGain = delay.connections[0].dest;
    const encGains = pathGain.connections.map((c) => c.dest);
    expect(encGains.length).toBe(4);
    const gainInto = (node, bus) => {
      // total gain from `node` to `bus` through at most one rotator gain
      let g = 0;
      for (const c of node.connections) {
        if (c.dest === bus) g += 1;
        else if (c.dest.kind === 'gain') for (const c2 of c.dest.connections) if (c2.dest === bus) g += c.dest.gain.last;
      }
      return g;
    };
    const convolvers = ctx.nodes.filter((n) => n.kind === 'convolver');
    const rotBuses = convolvers.map((conv) => ctx.nodes.find((n) => n.connections.some((c) => c.dest === conv)));
    for (let ch = 0; ch < 4; ch++) {
      let total = 0;
      for (const enc of encGains) {
        const bus = enc.connections[0].dest;
        total += enc.gain.last * gainInto(bus, rotBuses[ch]);
      }
      expect(total).toBeCloseTo(expected[ch], 10);
    }
    // Path gain and delay: eq. (6) with alpha 1.4 beyond 1 m, omni; eq. (7).
    expect(pathGain.gain.last).toBeCloseTo(r ** -1.4, 12);
    expect(delay.delayTime.last).toBeCloseTo(r / 343, 12);
  });
});
