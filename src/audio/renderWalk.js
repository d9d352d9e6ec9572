// Offline rendering of a listener walk with the same engine the page runs, on an
// OfflineAudioContext: the control loop ticks at 100 Hz (default) with the pose one ramp length
// ahead, so every ramp lands on the walk's exact value at its end.
import { WalkEngine } from './engine.js';
import { poseTrack } from './poseTrack.js';
import { n3dToAmbix } from './ambix.js';

/**
 * @typedef {object} WalkOptions
 * @property {any} OfflineAudioContext  constructor (native or node-web-audio-api)
 * @property {any} [AudioWorkletNode]   the matching class, for NFC
 * @property {number} sampleRate
 * @property {import('../acoustics/types.js').RenderPlan} plan
 * @property {import('../hrtf/types.js').DecoderFilters} decoder
 * @property {(ctx: BaseAudioContext) => Promise<AudioBuffer[]>} loadBuffers  decode plan.buffers in this context
 * @property {import('./poseTrack.js').TimedPose[]} poses  the walk (degrees)
 * @property {number} [duration]   s; default: the last pose's t
 * @property {number} [tickRate]   control ticks per second (default 100)
 * @property {number} [refRadius]  NFC reference radius, m
 * @property {number} [volume]
 * @property {boolean} [hoa]       also return the head-relative Ambisonics stream as AmbiX (3D only)
 * @property {(ctx: BaseAudioContext) => Promise<void>} [prepare]  e.g. loadWorklets, before the graph is built
 * @property {(engine: WalkEngine, time: number) => void} [onTick]  called after every tick, before rendering starts (tests)
 */

/**
 * @param {WalkOptions} o
 * @returns {Promise<{left: Float32Array, right: Float32Array, sampleRate: number, hoa: Float32Array[]|null,
 *   nodeCounts: Record<string, number>, notes: string[]}>}  notes: the plan's and the engine's stated clamps
 */
export async function renderWalk(o) {
  if (!o || typeof o.OfflineAudioContext !== 'function') throw new TypeError('renderWalk: pass OfflineAudioContext (the constructor)');
  const rate = o.sampleRate;
  if (!Number.isInteger(rate) || rate < 8000 || rate > 384000) throw new RangeError(`renderWalk: sampleRate must be an integer 8000..384000 Hz, got ${rate}`);
  const z = o.plan?.room?.listenerStart?.z;
  const track = poseTrack(o.poses, { z, yaw: o.plan?.room?.listenerYaw });
  const duration = o.duration ?? track.duration;
  if (typeof duration !== 'number' || !(duration > 0) || !Number.isFinite(duration)) {
    throw new RangeError(`renderWalk: duration must be positive (give one for a single pose), got ${duration}`);
  }
  const tickRate = o.tickRate ?? 100;
  if (!(tickRate > 0) || tickRate > 1000) throw new RangeError(`renderWalk: tickRate must be in (0, 1000] Hz, got ${tickRate}`);
  const hoaChannels = o.hoa ? o.plan.channels : 0;
  if (o.hoa && o.plan.settings.type !== '3D') {
    throw new RangeError(`renderWalk: the AmbiX stream needs 3D Ambisonics, the plan is ${o.plan.settings.type}`);
  }
  const outChannels = 2 + hoaChannels;
  if (outChannels > 32) throw new RangeError(`renderWalk: ${outChannels} output channels exceed Web Audio's 32`);

  const length = Math.ceil(duration * rate);
  const ctx = new o.OfflineAudioContext({ numberOfChannels: outChannels, length, sampleRate: rate });
  if (o.prepare) await o.prepare(ctx);
  const buffers = await o.loadBuffers(ctx);

  /** @type {AudioNode} */
  let destination = ctx.destination;
  let merger = null;
  if (o.hoa) {
    merger = ctx.createChannelMerger(outChannels);
    merger.connect(ctx.destination);
    const split = ctx.createChannelSplitter(2);
    split.connect(merger, 0, 0);
    split.connect(merger, 1, 1);
    destination = split;
  }
  const engine = new WalkEngine(ctx, {
    plan: o.plan, buffers, decoder: o.decoder, destination, pose: track.at(0),
    AudioWorkletNode: o.AudioWorkletNode, refRadius: o.refRadius, volume: o.volume,
  });
  if (merger) engine.connectAmbisonicsTap(merger, 2);
  engine.start(0);

  // Every tick is scheduled before rendering starts: AudioParam automation is on the context
  // clock, so this is the same trajectory the page produces live. (Suspending the offline context
  // at each tick would be the other way, but node-web-audio-api 1.0.9 rejects a few per cent of
  // suspend() calls at random with "Panic in async function".) Parts faded out by a switch are
  // kept until the end, since disposing them now would cut them before they were ever heard.
  engine.deferDisposal = true;
  for (let k = 1; k / tickRate < duration; k++) {
    const t = k / tickRate;
    engine.setPose(track.at(t + engine.rampTime));
    engine.tick(t);
    if (o.onTick) o.onTick(engine, t);
  }
  await engine.sync();
  const rendered = await ctx.startRendering();
  const nodeCounts = engine.nodeCounts();
  const channel = (/** @type {number} */ c) => Float32Array.from(rendered.getChannelData(c));
  const result = {
    left: channel(0),
    right: channel(1),
    sampleRate: rate,
    hoa: o.hoa ? n3dToAmbix(Array.from({ length: hoaChannels }, (_, c) => channel(2 + c)), o.plan.settings.type, o.plan.settings.order) : null,
    nodeCounts,
    notes: [...(/** @type {{notes?: string[]}} */ (o.plan).notes ?? []), ...engine.notes.list()],
  };
  engine.dispose();
  return result;
}
