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
 * @property {number} K          objects
 * @property {number} duration   s of audio
 * @property {number} timeoutMs
 */

/**
 * @param {RenderSpec} spec
 */
export async function runOurs(spec) {
  const scene = syntheticScene(spec.K, { nfc: !!spec.nfc });
  const plan = makeRenderPlan(scene, { type: spec.type, order: spec.order, imageOrder: spec.imageOrder, nfc: !!spec.nfc, encoder: spec.encoder });
  const decoder = await decoderFor(spec.type, spec.order);
  const ctx = new OfflineAudioContext({ numberOfChannels: 2, length: Math.ceil(spec.duration * RATE), sampleRate: RATE });
  if (plan.counts.nfc > 0 || plan.settings.encoder === 'worklet') await loadWorklets(ctx);
  const b0 = performance.now();
  const noise = noiseBuffer(ctx);
  const engine = new WalkEngine(ctx, {
    plan, buffers: plan.buffers.map(() => noise), decoder, pose: walkPose(0), AudioWorkletNode,
  });
  engine.start(0);
  const buildMs = performance.now() - b0;
  const built = engine.nodeCounts();
  const heap = /** @type {any} */ (performance).memory?.usedJSHeapSize ?? null;
  const timing = await timedRender(ctx, {
    label: `ours ${spec.type} N=${spec.order} io=${spec.imageOrder} K=${spec.K}`,
    timeoutMs: spec.timeoutMs,
    tick: spec.still ? undefined : (t) => {
      engine.setPose(walkPose(t + engine.rampTime));
      engine.tick(t);
    },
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
