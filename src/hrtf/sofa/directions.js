// From head-frame source vectors to the direction list of an HrirSet: one radius, no duplicates.
// A set mixing radii would mix near-field and far-field responses under one decoder, so we keep
// the most populated radius (ties: the larger, closer to the far field). Duplicate directions
// (re-measurements, or a pole stored at several azimuths) are merged by averaging their IRs.

import { HrtfError } from './HrtfError.js';

/** Directions closer than this are the same measurement point. */
export const DUPLICATE_TOLERANCE_RAD = 0.01 * Math.PI / 180;
const CELL = 2 * Math.sin(DUPLICATE_TOLERANCE_RAD / 2);

/**
 * @typedef {object} DirectionPlan
 * @property {number} radius             m, the kept radius (rounded to the millimetre)
 * @property {{radius:number, count:number}[]} droppedRadii
 * @property {number[][]} groups          per output direction, the measurement indices merged into it
 * @property {Float64Array} azimuth       rad in [-π, π], float32-exact (so the packed format is lossless)
 * @property {Float64Array} elevation     rad
 * @property {number} merged              measurements folded into another one
 */

/**
 * @param {Float64Array} vectors  M*3, head frame, metres
 * @returns {DirectionPlan}
 */
export function planDirections(vectors) {
  const M = vectors.length / 3;
  const byRadius = new Map();
  for (let m = 0; m < M; m++) {
    const r = Math.hypot(vectors[3 * m], vectors[3 * m + 1], vectors[3 * m + 2]);
    if (!Number.isFinite(r)) throw new HrtfError(`SourcePosition of measurement ${m} is not finite`);
    if (r < 1e-6) throw new HrtfError(`SourcePosition of measurement ${m} coincides with the listener: it has no direction`);
    const key = Math.round(r * 1000);
    if (!byRadius.has(key)) byRadius.set(key, []);
    byRadius.get(key).push(m);
  }
  const ranked = [...byRadius.entries()].sort((a, b) => b[1].length - a[1].length || b[0] - a[0]);
  const [keptKey, kept] = ranked[0];
  const droppedRadii = ranked.slice(1).map(([k, list]) => ({ radius: k / 1000, count: list.length }));

  const cells = new Map();
  const groups = [];
  const units = [];
  for (const m of kept) {
    const r = Math.hypot(vectors[3 * m], vectors[3 * m + 1], vectors[3 * m + 2]);
    const u = [vectors[3 * m] / r, vectors[3 * m + 1] / r, vectors[3 * m + 2] / r];
    const c = u.map((v) => Math.floor(v / CELL));
    let found = -1;
    for (let dx = -1; dx <= 1 && found < 0; dx++) {
      for (let dy = -1; dy <= 1 && found < 0; dy++) {
        for (let dz = -1; dz <= 1 && found < 0; dz++) {
          for (const g of cells.get(`${c[0] + dx},${c[1] + dy},${c[2] + dz}`) ?? []) {
            const w = units[g];
            const chord = Math.hypot(u[0] - w[0], u[1] - w[1], u[2] - w[2]);
            if (chord <= CELL) { found = g; break; }
          }
        }
      }
    }
    if (found >= 0) {
      groups[found].push(m);
      continue;
    }
    const key = c.join(',');
    if (!cells.has(key)) cells.set(key, []);
    cells.get(key).push(groups.length);
    groups.push([m]);
    units.push(u);
  }
  const azimuth = new Float64Array(groups.length);
  const elevation = new Float64Array(groups.length);
  units.forEach(([x, y, z], i) => {
    azimuth[i] = Math.fround(Math.atan2(y, x));
    elevation[i] = Math.fround(Math.atan2(z, Math.hypot(x, y)));
  });
  // fround may step just outside ±π/2 or ±π; clamp back to the float32 inside the interval.
  const halfPi = Math.fround(Math.PI / 2) > Math.PI / 2 ? Math.fround(Math.PI / 2 - 1e-7) : Math.fround(Math.PI / 2);
  const pi = Math.fround(Math.PI) > Math.PI ? Math.fround(Math.PI - 1e-7) : Math.fround(Math.PI);
  for (let i = 0; i < groups.length; i++) {
    elevation[i] = Math.max(-halfPi, Math.min(halfPi, elevation[i]));
    azimuth[i] = Math.max(-pi, Math.min(pi, azimuth[i]));
  }
  return { radius: keptKey / 1000, droppedRadii, groups, azimuth, elevation, merged: kept.length - groups.length };
}
