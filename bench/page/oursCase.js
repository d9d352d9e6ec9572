// Our engine on the synthetic scene: the real plan, the real WalkEngine, the real NFC worklet.
import { makeRenderPlan } from '../../src/plan/renderPlan.js';
import { WalkEngine } from '../../src/audio/engine.js';
import { loadWorklets } from '../../src/audio/worklets/loadWorklets.js';
import { syntheticScene } from './syntheticScene.js';
import { noiseBuffer } from './noise.js';
import { walkPose } from './walk.js';
import { decoderFor } from './decoders.js';
import { timedRender } from './timedRender.js';

export const RATE = 48000;

/**
 * @typedef {object} RenderSpec
 * @property {'3D'|'2D'|'mixed'} type
 * @property {number} order
 * @property {0|1|2} imageOrder
 * @property {boolean} [nfc]     NFC on every object (and the global switch on)
 * @property {boolean} [still]   the listener stands still: no parameter ramps after the start
 * @property {'worklet'|'nodes'} [encoder]  default: the plan's (worklet in Chromium)
 * @property {boolean} [noSync]  worklet: never wait for its gains, at the start or at ticks (to show why we do)
 * @property {number} K          objects
 * @property {number} duration   s of audio
 * @property {number} timeoutMs
 */

/**
 * Our engine on a fresh offline context, built and started, the worklet's first gains delivered.
 * @param {RenderSpec} spec
 * @param {(ctx: BaseAudioContext) => AudioBuffer} [source]  one buffer for every object; default looping noise
 */
export async function buildOurs(spec, source = noiseBuffer) {
  const scene = syntheticScene(spec.K, { nfc: !!spec.nfc });
  const plan = makeRenderPlan(scene, { type: spec.type, order: spec.order, imageOrder: spec.imageOrder, nfc: !!spec.nfc, encoder: spec.encoder });
  const decoder = await decoderFor(spec.type, spec.order);
  const ctx = new OfflineAudioContext({ numberOfChannels: 2, length: Math.ceil(spec.duration * RATE), sampleRate: RATE });
  const worklet = plan.settings.encoder === 'worklet';
  if (plan.counts.nfc > 0 || worklet) await loadWorklets(ctx);
  const b0 = performance.now();
  const buffer = source(ctx);
  const engine = new WalkEngine(ctx, {
    plan, buffers: plan.buffers.map(() => buffer), decoder, pose: walkPose(0), AudioWorkletNode,
  });
  engine.start(0);
  const buildMs = performance.now() - b0;
  // The start's gains travel by port message: a render that began first would open on stale gains.
  if (worklet && !spec.noSync) await engine.sync();
  /** @param {number} t */
  const tick = (t) => {
    engine.setPose(walkPose(t + engine.rampTime));
    engine.tick(t);
    // Suspended offline, the render would run on past this tick's ramps before the message lands.
    return worklet && !spec.noSync ? engine.sync() : undefined;
  };
  return { ctx, plan, engine, buildMs, tick: spec.still ? undefined : tick };
}

/**
 * @param {RenderSpec} spec
 * @param {(b: AudioBuffer) => void} [onRendered]
 */
export async function runOurs(spec, onRendered) {
  const { ctx, plan, engine, buildMs, tick } = await buildOurs(spec);
  const built = engine.nodeCounts();
  const heap = /** @type {any} */ (performance).memory?.usedJSHeapSize ?? null;
  const timing = await timedRender(ctx, {
    label: `ours ${spec.type} N=${spec.order} io=${spec.imageOrder} K=${spec.K} ${plan.settings.encoder}`,
    timeoutMs: spec.timeoutMs,
    tick,
    onRendered,
  });
  engine.dispose();
  return {
    ...timing, buildMs, paths: plan.paths.length, nodes: built.total, encoder: plan.settings.encoder,
    countsMatch: sameCounts(plan.counts, built), heap,
  };
}

/**
 * @param {Record<string, number>} planned
 * @param {Record<string, number>} built
 */
export function sameCounts(planned, built) {
  const keys = new Set([...Object.keys(planned), ...Object.keys(built)]);
  for (const k of keys) if ((planned[k] ?? 0) !== (built[k] ?? 0)) return false;
  return true;
}
