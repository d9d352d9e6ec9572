// Virtual loudspeaker layouts of the VLS decoder (paper section IV-B): a t-design of degree 2N+1
// for 3D and mixed, 2N+2 equally spaced on the horizon for 2D. Degree 2N+1 (not JSAmbisonics' 2N)
// makes the sampling decoder exact for products of order-N harmonics with one degree to spare.

import { channelCount } from '../../ambisonics/channels.js';
import { tDesignDirections } from '../../ambisonics/tdesign.js';

/**
 * @param {import('../../acoustics/types.js').AmbiType} type
 * @param {number} order
 * @returns {{azimuth: Float64Array, elevation: Float64Array}}
 */
export function virtualSpeakers(type, order) {
  channelCount(type, order);
  if (type === '2D') {
    const L = 2 * order + 2;
    const azimuth = new Float64Array(L);
    for (let q = 0; q < L; q++) azimuth[q] = (2 * Math.PI * q) / L;
    return { azimuth, elevation: new Float64Array(L) };
  }
  return tDesignDirections(2 * order + 1);
}
