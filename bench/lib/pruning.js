// The "leave out what is not needed" rows: what the plan's pruning saves, measured on the same
// scene, and the built graph checked against plan.counts.

const us = (p) => (p && p.usPerQuantum > 0 ? p.usPerQuantum : null);
const fmt = (v, unit) => (v == null ? '–' : `${v.toFixed(0)} ${unit}`);

/** @param {any} R */
export function pruningRows(R) {
  const find = (pred, K) => R.sweeps.find((s) => pred(s.setting))?.points.find((p) => p.K === K);
  const base = (s) => s.engine === 'ours' && s.type === '3D' && s.order === 3 && !s.nfc && !s.still;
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
