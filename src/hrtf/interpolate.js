// HRIR at an arbitrary direction from a measured set, by modified Shepard interpolation over the k
// nearest measured directions: w_i = ((R - d_i) / (R d_i))^2 with d_i the chord distance and R the
// distance of the (k+1)-th nearest. A neighbour's weight falls to zero exactly when it stops being
// among the k nearest, so the result is continuous as the direction moves (plain inverse-distance
// weighting of k neighbours jumps there), and it equals the measurement at a measured direction.
// Outside the measured grid (MIT KEMAR has nothing below -40 degrees) the nearest directions are
// those on the grid's edge, so the result falls back to the edge measurements automatically.
// With `align` (the default) each ear's neighbours are first shifted to their weighted mean onset,
// so the blend keeps one onset instead of summing delayed copies (a comb filter); the onset itself
// is interpolated with the same weights.

import { checkHrirSet } from './decoder/check-hrir-set.js';
import { onsetTime, addShifted } from './decoder/onset.js';

/** @typedef {import('./types.js').HrirSet} HrirSet */

/** @typedef {{neighbours?: number, align?: boolean}} InterpolationOptions */

/**
 * @param {HrirSet} set
 * @param {InterpolationOptions} [options]  neighbours k (default 3); align onsets (default true)
 */
export function createHrirInterpolator(set, options = {}) {
  checkHrirSet(set);
  const k = options.neighbours ?? 3;
  if (!Number.isInteger(k) || k < 1) throw new RangeError(`neighbours must be an integer >= 1, got ${k}`);
  const align = options.align ?? true;
  if (typeof align !== 'boolean') throw new TypeError(`align must be a boolean, got ${JSON.stringify(align)}`);
  const M = set.count;
  const L = set.length;
  const onsets = align ? { left: new Float64Array(M), right: new Float64Array(M) } : null;
  for (let q = 0; onsets && q < M; q++) {
    onsets.left[q] = onsetTime(set.left, q * L, L);
    onsets.right[q] = onsetTime(set.right, q * L, L);
  }
  const xyz = unitVectors(set.azimuth, set.elevation);
  const used = Math.min(k, M);

  /**
   * Indices and weights (summing to 1) of the measurements that make up direction (az, el).
   * @param {number} azimuth  rad
   * @param {number} elevation  rad
   * @returns {{indices: Int32Array, weights: Float64Array}}
   */
  function weights(azimuth, elevation) {
    if (!Number.isFinite(azimuth) || !Number.isFinite(elevation)) {
      throw new RangeError(`direction must be finite radians, got ${azimuth}, ${elevation}`);
    }
    const u = [Math.cos(azimuth) * Math.cos(elevation), Math.sin(azimuth) * Math.cos(elevation), Math.sin(elevation)];
    // Keep the k+1 smallest chord distances by insertion into a short sorted list.
    const best = new Float64Array(used + 1).fill(Infinity);
    const idx = new Int32Array(used + 1).fill(-1);
    for (let q = 0; q < M; q++) {
      const dx = xyz[3 * q] - u[0], dy = xyz[3 * q + 1] - u[1], dz = xyz[3 * q + 2] - u[2];
      const d = dx * dx + dy * dy + dz * dz;
      if (d >= best[used]) continue;
      let j = used;
      while (j > 0 && best[j - 1] > d) { best[j] = best[j - 1]; idx[j] = idx[j - 1]; j--; }
      best[j] = d;
      idx[j] = q;
    }
    const d = Array.from(best, Math.sqrt);
    if (d[0] < 1e-9) return { indices: Int32Array.of(idx[0]), weights: Float64Array.of(1) };
    // With fewer than k+1 measurements there is no (k+1)-th: a radius beyond the farthest keeps
    // every weight positive.
    const R = used < k || !Number.isFinite(d[used]) ? 2 * d[used - 1] + 1e-9 : d[used];
    const w = new Float64Array(used);
    let sum = 0;
    for (let i = 0; i < used; i++) {
      const v = (R - d[i]) / (R * d[i]);
      w[i] = v * v;
      sum += w[i];
    }
    if (!(sum > 0)) {
      // All k neighbours tie with the (k+1)-th (e.g. the pole of a ring grid): share equally
      // among the nearest ones.
      for (let i = 0; i < used; i++) w[i] = d[i] - d[0] < 1e-12 ? 1 : 0;
      sum = w.reduce((a, b) => a + b, 0);
    }
    for (let i = 0; i < used; i++) w[i] /= sum;
    return { indices: idx.slice(0, used), weights: w };
  }

  /**
   * @param {number} azimuth  rad, head frame
   * @param {number} elevation  rad
   * @returns {{left: Float32Array, right: Float32Array}}
   */
  function hrir(azimuth, elevation) {
    const { indices, weights: w } = weights(azimuth, elevation);
    const left = new Float32Array(L);
    const right = new Float32Array(L);
    for (const [ear, out] of /** @type {const} */ ([['left', left], ['right', right]])) {
      const data = set[ear];
      let target = 0;
      if (onsets) for (let i = 0; i < indices.length; i++) target += w[i] * onsets[ear][indices[i]];
      for (let i = 0; i < indices.length; i++) {
        const shift = onsets && indices.length > 1 ? target - onsets[ear][indices[i]] : 0;
        addShifted(data, indices[i] * L, L, shift, w[i], out);
      }
    }
    return { left, right };
  }

  return { weights, hrir };
}

/**
 * One-off convenience; build an interpolator once when querying many directions.
 * @param {HrirSet} set
 * @param {number} azimuth
 * @param {number} elevation
 * @param {InterpolationOptions} [options]
 * @returns {{left: Float32Array, right: Float32Array}}
 */
export function interpolateHrir(set, azimuth, elevation, options) {
  return createHrirInterpolator(set, options).hrir(azimuth, elevation);
}

/**
 * @param {ArrayLike<number>} azimuth
 * @param {ArrayLike<number>} elevation
 * @returns {Float64Array}
 */
export function unitVectors(azimuth, elevation) {
  const out = new Float64Array(azimuth.length * 3);
  for (let q = 0; q < azimuth.length; q++) {
    const c = Math.cos(elevation[q]);
    out[3 * q] = c * Math.cos(azimuth[q]);
    out[3 * q + 1] = c * Math.sin(azimuth[q]);
    out[3 * q + 2] = Math.sin(elevation[q]);
  }
  return out;
}
