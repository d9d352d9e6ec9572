// Both encoders must play the same thing: one walking render through each, sample by sample. The
// worklet run that does not wait for its port messages shows what the waiting is for.
import { runOurs } from './oursCase.js';

/**
 * @param {AudioBuffer} a
 * @param {AudioBuffer} b
 */
function maxDifference(a, b) {
  let diff = 0, peak = 0;
  for (let c = 0; c < a.numberOfChannels; c++) {
    const x = a.getChannelData(c), y = b.getChannelData(c);
    for (let i = 0; i < x.length; i++) {
      const d = Math.abs(x[i] - y[i]);
      // NaN must fail the check, and Math.max would carry it anyway, but be explicit.
      if (!(d <= diff)) diff = Number.isNaN(d) ? Infinity : d;
      const v = Math.abs(x[i]);
      if (v > peak) peak = v;
    }
  }
  return { diff, peak };
}

/**
 * @param {Omit<import('./oursCase.js').RenderSpec, 'encoder'|'noSync'>} spec
 */
export async function encoderCheck(spec) {
  /** @type {Record<string, AudioBuffer>} */
  const out = {};
  /** @type {Record<string, {encoder:'worklet'|'nodes', noSync?:boolean}>} */
  const runs = { nodes: { encoder: 'nodes' }, worklet: { encoder: 'worklet' }, workletNoSync: { encoder: 'worklet', noSync: true } };
  const encoders = {};
  for (const [name, extra] of Object.entries(runs)) {
    const r = await runOurs({ ...spec, ...extra }, (b) => { out[name] = b; });
    encoders[name] = r.encoder;
    if (!out[name]) throw new Error(`encoderCheck: the ${name} render returned no output`);
  }
  const synced = maxDifference(out.nodes, out.worklet);
  const unsynced = maxDifference(out.nodes, out.workletNoSync);
  return { spec, encoders, peak: synced.peak, maxDiff: synced.diff, maxDiffNoSync: unsynced.diff };
}
