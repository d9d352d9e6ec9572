// Estimated render-thread load of a plan, from the benchmark's cost model (src/ui/costModel.json,
// made by scripts/cost-model.js): Chromium exposes no render capacity, and a user choosing image
// order 2 for 32 sources wants to know before the audio breaks up.
import costModel from './costModel.json';

/**
 * @param {{paths:number, channels:number, encoder?:string, nfcPaths?:number}} graph
 * @param {number} sampleRate Hz
 * @param {{model: Record<string, {a:number, b:number, nfc?:number}>}} [cost]
 * @returns {number|null} fraction of one core, or null when the model has no row for the encoder
 */
export function estimateLoad(graph, sampleRate, cost = costModel) {
  const m = cost.model[graph.encoder || 'nodes'] || cost.model.nodes;
  if (!m || !(sampleRate > 0)) return null;
  const quantumUs = (128 / sampleRate) * 1e6;
  return (graph.paths * (m.a + m.b * graph.channels) + (graph.nfcPaths || 0) * (m.nfc || 0)) / quantumUs;
}

/**
 * The estimate for a render plan. NFC paths are counted from the paths, not from NFC nodes: with
 * the worklet encoder they build no node of their own but still cost their filters.
 * @param {import('../acoustics/types.js').RenderPlan} plan
 * @param {number} sampleRate Hz
 * @param {Parameters<typeof estimateLoad>[2]} [cost]
 */
export function estimatePlanLoad(plan, sampleRate, cost) {
  const nfcPaths = plan.paths.reduce((n, p) => n + (p.nfc ? 1 : 0), 0);
  return estimateLoad({ paths: plan.paths.length, channels: plan.channels, encoder: plan.settings.encoder, nfcPaths }, sampleRate, cost);
}
