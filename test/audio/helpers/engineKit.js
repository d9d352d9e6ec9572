// Builds engines on the fake context with the real plan, the real decoder design and the synthetic
// HRIR set, and reads the recorded graph back.
import { FakeContext } from '../fakeContext.js';
import { WalkEngine } from '../../../src/audio/engine.js';
import { designDecoder } from '../../../src/hrtf/design.js';
import { sphericalHeadHrirs } from './hrirFixture.js';

const hrirs = sphericalHeadHrirs();
const decoders = new Map();

/**
 * @param {import('../../../src/acoustics/types.js').AmbiType} type
 * @param {number} order
 * @param {'vls'|'magls'} [method]
 */
export function decoderFor(type, order, method = 'vls') {
  const key = `${type}/${order}/${method}`;
  if (!decoders.has(key)) decoders.set(key, designDecoder(hrirs, { type, order, method, maxRE: false }));
  return decoders.get(key);
}

/** @param {import('../../../src/acoustics/types.js').RenderPlan} plan @param {number} rate */
export function fakeBuffersFor(ctx, plan) {
  return plan.buffers.map((b) => ctx.createBuffer(b.channels, 480, ctx.sampleRate));
}

/**
 * @param {import('../../../src/acoustics/types.js').RenderPlan} plan
 * @param {object} [extra] more engine options
 */
export function fakeEngine(plan, extra = {}) {
  const ctx = new FakeContext();
  const engine = new WalkEngine(/** @type {any} */ (ctx), {
    plan, buffers: fakeBuffersFor(ctx, plan), decoder: decoderFor(plan.settings.type, plan.settings.order),
    AudioWorkletNode: ctx.AudioWorkletNode, refRadius: 1.5, ...extra,
  });
  return { ctx, engine };
}
