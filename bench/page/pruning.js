// "Leave out what is not needed": the graph our plan builds for a scene, against the graph it would
// build if nothing were pruned, both counted by the engine after building them.
import { makeRenderPlan } from '../../src/plan/renderPlan.js';
import { WalkEngine } from '../../src/audio/engine.js';
import { loadWorklets } from '../../src/audio/worklets/loadWorklets.js';
import { syntheticScene } from './syntheticScene.js';
import { decoderFor } from './decoders.js';
import { sameCounts, RATE } from './oursCase.js';

/**
 * Node counts of the built graph for a synthetic scene; no render.
 * @param {{K:number, type:'3D'|'2D'|'mixed', order:number, imageOrder:0|1|2, nfc:boolean, encoder?:'worklet'|'nodes'}} s
 */
export async function builtCounts(s) {
  const plan = makeRenderPlan(syntheticScene(s.K, { nfc: s.nfc }), { type: s.type, order: s.order, imageOrder: s.imageOrder, nfc: s.nfc, encoder: s.encoder });
  const ctx = new OfflineAudioContext({ numberOfChannels: 2, length: 128, sampleRate: RATE });
  if (plan.counts.nfc > 0 || plan.settings.encoder === 'worklet') await loadWorklets(ctx);
  const engine = new WalkEngine(ctx, { plan, buffers: plan.buffers.map(() => ctx.createBuffer(1, 128, RATE)), decoder: await decoderFor(s.type, s.order), AudioWorkletNode });
  const built = engine.nodeCounts();
  engine.dispose();
  return { ...s, paths: plan.paths.length, planCounts: plan.counts, builtCounts: built, countsMatch: sameCounts(plan.counts, built) };
}
