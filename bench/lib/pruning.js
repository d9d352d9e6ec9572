// The "leave out what is not needed" rows: what the plan's pruning saves, measured on the same
// scene, and the built graph checked against plan.counts. Also the two encoders side by side and
// the cost of silence after sound.
import { encoderOf } from './sweep.js';

const us = (p) => (p && p.usPerQuantum > 0 ? p.usPerQuantum : null);
const fmt = (v, unit) => (v == null ? '–' : `${v.toFixed(0)} ${unit}`);

/** @param {any} R */
export function pruningRows(R) {
  const find = (pred, K) => R.sweeps.find((s) => pred(s.setting))?.points.find((p) => p.K === K);
  const base = (s) => s.engine === 'ours' && encoderOf(s) === 'worklet' && s.type === '3D' && s.order === 3 && !s.nfc && !s.still;
  const rows = [];
  const K = 16;
  const add = (what, a, b) => {
    rows.push({ what, without: fmt(us(a), 'µs/q'), with: fmt(us(b), 'µs/q'), saved: us(a) && us(b) ? `${(100 * (1 - us(a) / us(b))).toFixed(0)} % of the CPU` : '–' });
  };
  add(`NFC only where asked (none) vs NFC on all ${K} objects (3D N=3, image order 0)`,
    find((s) => base(s) && s.imageOrder === 0, K), find((s) => s.engine === 'ours' && s.nfc && s.imageOrder === 0, K));
  add(`image order 0 (no reflection paths built) vs 1 (3D N=3, K=${K})`,
    find((s) => base(s) && s.imageOrder === 0, K), find((s) => base(s) && s.imageOrder === 1, K));
  add(`listener standing still (no ramps scheduled) vs walking (3D N=3, image order 0, K=${K})`,
    find((s) => s.engine === 'ours' && s.still && s.imageOrder === 0, K), find((s) => base(s) && s.imageOrder === 0, K));
  // Node counts: the low-pass only on reflected paths, NFC only on the objects that ask for it.
  for (const c of R.countCases ?? []) {
    const n = c.planCounts;
    const naive = n.total + (c.paths - n.lowpasses) + (c.paths - n.nfc);
    rows.push({
      what: `nodes, K=${c.K} ${c.type} N=${c.order} io=${c.imageOrder} NFC ${c.nfc ? 'on' : 'off'}: plan vs a low-pass and NFC on every path`,
      without: `${n.total} nodes`, with: `${naive} nodes`, saved: `${naive - n.total} nodes`,
    });
  }
  return rows;
}

/** @param {any} R */
export function countRows(R) {
  const rows = [];
  for (const s of R.startup ?? []) rows.push({ label: `${s.scene} (${s.settings.type} N=${s.settings.order}, io ${s.settings.imageOrder}, NFC ${s.settings.nfc})`, paths: s.paths, planned: s.planCounts.total, built: s.builtCounts.total, match: s.countsMatch });
  for (const c of R.countCases ?? []) rows.push({ label: `synthetic K=${c.K} ${c.type} N=${c.order} io=${c.imageOrder} NFC ${c.nfc}`, paths: c.paths, planned: c.planCounts.total, built: c.builtCounts.total, match: c.countsMatch });
  return rows;
}

/**
 * Every setting measured with both encoders: the GainNode encoder's cost and capacity next to the
 * worklet's.
 * @param {any[]} caps  from capacities()
 */
export function encoderRows(caps) {
  const plain = (s) => s.engine === 'ours' && !s.nfc && !s.still;
  const same = (a, b) => a.type === b.type && a.order === b.order && a.imageOrder === b.imageOrder;
  return caps.filter((c) => plain(c.setting) && encoderOf(c.setting) === 'nodes').map((n) => {
    const w = caps.find((c) => plain(c.setting) && encoderOf(c.setting) === 'worklet' && same(c.setting, n.setting));
    const s = n.setting;
    return {
      label: `${s.type} N=${s.order}, image order ${s.imageOrder}`,
      setting: { type: s.type, order: s.order, imageOrder: s.imageOrder },
      workletUsPerPath: w?.usPerPathQuantum ?? null,
      nodesUsPerPath: n.usPerPathQuantum,
      workletPaths: w?.pathsAtRealTime ?? null,
      nodesPaths: n.pathsAtRealTime,
      pathsRatio: w?.pathsAtRealTime != null && n.pathsAtRealTime ? w.pathsAtRealTime / n.pathsAtRealTime : null,
    };
  });
}

/**
 * Render-thread CPU per audio second while sound plays and during the silence after it.
 * @param {any} v  the page's runSilence result
 * @param {number|null} cpuMs  start probe to end probe
 * @param {Record<string, number>} marks  start probe to each named probe, ms
 */
export function silenceRow(v, cpuMs, marks) {
  const sound = marks.soundEnd != null && v.soundSpan > 0 ? marks.soundEnd / v.soundSpan : null;
  const silence = cpuMs != null && marks.silence != null && v.silenceSpan > 0 ? (cpuMs - marks.silence) / v.silenceSpan : null;
  return {
    encoder: v.encoder, paths: v.paths, soundSeconds: v.soundSpan, silenceSeconds: v.silenceSpan,
    soundMsPerSecond: sound, silenceMsPerSecond: silence,
    ratio: sound != null && silence != null && sound > 0 ? silence / sound : null,
    subnormal: v.subnormal, silentPeak: v.silentPeak,
  };
}
