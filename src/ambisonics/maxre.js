// max-rE weights (Daniel; Zotter & Frank, "Ambisonics", 2019, ch. 3): the per-degree taper that
// maximises the energy vector's length r_E and so narrows the decoded source.

import { channelCount, channelDegrees, checkTypeOrder } from './channels.js';
import { largestLegendreRoot, legendrePolynomials } from './legendre.js';

/** @typedef {import('../acoustics/types.js').AmbiType} AmbiType */
/** @typedef {'amplitude'|'energy'} MaxReNormalization */

/**
 * Weights a_0..a_N per degree.
 * - 3D: a_n = P_n(r_E), r_E the largest root of P_{N+1}.
 * - 2D: a_n = cos(n pi / (2N+2)).
 * - mixed: the 2D weights of order N, also for the first-order height channel. The mixed set's
 *   resolution is that of 2D order N in the horizontal plane, where it matters; its height
 *   component is only first order, but weighting Z like X and Y keeps the first-order part a
 *   rotationally symmetric pattern (a 3D first-order max-rE for Z alone would squash it).
 * normalization 'amplitude' keeps a_0 = 1 (unchanged omnidirectional pressure, the definition);
 * 'energy' scales all weights so that sum over channels of a^2 equals the channel count, i.e. a
 * diffuse field keeps its energy.
 * @param {AmbiType} type
 * @param {number} order
 * @param {{normalization?: MaxReNormalization}} [options]
 * @returns {Float64Array} length order+1
 */
export function maxReDegreeWeights(type, order, options = {}) {
  checkTypeOrder(type, order);
  const normalization = options.normalization ?? 'amplitude';
  if (normalization !== 'amplitude' && normalization !== 'energy') {
    throw new RangeError(`max-rE normalization must be 'amplitude' or 'energy', got ${JSON.stringify(normalization)}`);
  }
  let w;
  if (type === '3D') {
    w = legendrePolynomials(order, largestLegendreRoot(order + 1));
  } else {
    w = new Float64Array(order + 1);
    for (let n = 0; n <= order; n++) w[n] = Math.cos((n * Math.PI) / (2 * order + 2));
  }
  if (normalization === 'energy') {
    const degrees = channelDegrees(type, order);
    let sum = 0;
    for (const n of degrees) sum += w[n] * w[n];
    const g = Math.sqrt(degrees.length / sum);
    for (let n = 0; n <= order; n++) w[n] *= g;
  }
  return w;
}

/**
 * The same weights expanded to one per channel.
 * @param {AmbiType} type
 * @param {number} order
 * @param {{normalization?: MaxReNormalization}} [options]
 * @returns {Float64Array} length channelCount(type, order)
 */
export function maxReChannelWeights(type, order, options = {}) {
  const w = maxReDegreeWeights(type, order, options);
  const degrees = channelDegrees(type, order);
  const out = new Float64Array(channelCount(type, order));
  for (let i = 0; i < out.length; i++) out[i] = w[degrees[i]];
  return out;
}
