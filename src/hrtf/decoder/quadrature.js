// Quadrature weights for an arbitrary measured grid: the solid angle of each direction's Voronoi
// cell, estimated by assigning a dense, near-uniform (Fibonacci) set of sample directions to their
// nearest measured direction. Samples farther than `gapFactor` x the grid's largest
// nearest-neighbour spacing from every measurement belong to a hole in the grid (the bottom cap of
// MIT KEMAR) and are dropped, so a hole gets no weight instead of inflating its rim.

import { unitVectors } from '../interpolate.js';

/**
 * @param {ArrayLike<number>} azimuth  rad
 * @param {ArrayLike<number>} elevation  rad
 * @param {{samples?: number, gapFactor?: number}} [options]
 * @returns {{weights: Float64Array, covered: number}}  weights sum to `covered`, the fraction of the
 *   sphere the grid covers (1 for a complete grid), so that sum_q w_q f(q) ~ mean of f over the sphere
 */
export function gridWeights(azimuth, elevation, options = {}) {
  const M = azimuth.length;
  if (M < 1 || elevation.length !== M) throw new RangeError('grid needs matching, non-empty azimuth and elevation');
  const S = options.samples ?? Math.max(20000, 16 * M);
  const gapFactor = options.gapFactor ?? 1;
  const xyz = unitVectors(azimuth, elevation);
  const order = Array.from({ length: M }, (_, i) => i).sort((a, b) => xyz[3 * a + 2] - xyz[3 * b + 2]);
  const zs = Float64Array.from(order, (i) => xyz[3 * i + 2]);

  /**
   * Nearest measured direction to (x, y, z) and its squared chord distance; skip excludes one index.
   * Grid points are sorted by z, and |dz| bounds the chord, so the search stops once |dz| exceeds the
   * best distance found.
   * @param {number} x @param {number} y @param {number} z @param {number} skip
   */
  function nearest(x, y, z, skip) {
    let lo = 0, hi = M;
    while (lo < hi) { const mid = (lo + hi) >> 1; if (zs[mid] < z) lo = mid + 1; else hi = mid; }
    let best = Infinity, bestIdx = -1;
    for (let dir = -1; dir <= 1; dir += 2) {
      for (let j = dir < 0 ? lo - 1 : lo; j >= 0 && j < M; j += dir) {
        const dz = zs[j] - z;
        if (dz * dz >= best) break;
        const q = order[j];
        if (q === skip) continue;
        const dx = xyz[3 * q] - x, dy = xyz[3 * q + 1] - y;
        const d = dx * dx + dy * dy + dz * dz;
        if (d < best) { best = d; bestIdx = q; }
      }
    }
    return { index: bestIdx, d2: best };
  }

  let spacing = 0;
  for (let q = 0; q < M && M > 1; q++) {
    const { d2 } = nearest(xyz[3 * q], xyz[3 * q + 1], xyz[3 * q + 2], q);
    if (d2 > 1e-18) spacing = Math.max(spacing, Math.sqrt(d2));
  }
  // A lone direction, or all coincident ones, covers the whole sphere.
  const limit2 = spacing > 0 ? (gapFactor * spacing) ** 2 : Infinity;

  const counts = new Float64Array(M);
  const golden = Math.PI * (3 - Math.sqrt(5));
  let inside = 0;
  for (let s = 0; s < S; s++) {
    const z = 1 - (2 * s + 1) / S;
    const r = Math.sqrt(1 - z * z);
    const x = r * Math.cos(golden * s), y = r * Math.sin(golden * s);
    const { index, d2 } = nearest(x, y, z, -1);
    if (d2 > limit2) continue;
    counts[index] += 1;
    inside++;
  }
  const weights = new Float64Array(M);
  for (let q = 0; q < M; q++) weights[q] = counts[q] / S;
  return { weights, covered: inside / S };
}
