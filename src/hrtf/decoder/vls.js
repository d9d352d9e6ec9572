// Virtual-loudspeaker decoder (paper eqs. (2)-(4)) folded into SH-domain filters: decoding to L
// virtual speakers with D and convolving each with its HRIR equals convolving channel i with
// f_i = sum_q D[q,i] HRIR_q, which needs K filters per ear instead of L.
// D is the sampling decoder D = Y^T / L: on a t-design of degree >= 2N (and on 2N+2 equally spaced
// horizontal speakers for 2D) (1/L) sum_q Y_i(q) Y_j(q) = delta_ij, so sampling equals mode
// matching (the pseudo-inverse) exactly. A plane wave's speaker gains then sum to Y_0 = 1.

import { channelCount } from '../../ambisonics/channels.js';
import { shMatrix } from '../../ambisonics/sh.js';
import { createHrirInterpolator } from '../interpolate.js';
import { virtualSpeakers } from './speakers.js';

/**
 * @param {import('../types.js').HrirSet} set
 * @param {import('../../acoustics/types.js').AmbiType} type
 * @param {number} order
 * @returns {{left: Float64Array[], right: Float64Array[], length: number}}
 */
export function designVls(set, type, order) {
  const K = channelCount(type, order);
  const { azimuth, elevation } = virtualSpeakers(type, order);
  const L = azimuth.length;
  const Y = shMatrix(type, order, azimuth, elevation);
  const interp = createHrirInterpolator(set);
  const n = set.length;
  const left = Array.from({ length: K }, () => new Float64Array(n));
  const right = Array.from({ length: K }, () => new Float64Array(n));
  for (let q = 0; q < L; q++) {
    const h = interp.hrir(azimuth[q], elevation[q]);
    for (let i = 0; i < K; i++) {
      const d = Y[q * K + i] / L;
      const fl = left[i], fr = right[i];
      for (let t = 0; t < n; t++) {
        fl[t] += d * h.left[t];
        fr[t] += d * h.right[t];
      }
    }
  }
  return { left, right, length: n };
}
