// Entry point of the binaural decoder design: SH-domain filters for one Ambisonics type and order
// from an HRIR set, both ears designed independently (measured heads are not symmetric, so nothing
// is mirrored). Methods and equations: docs/decoders.md.

import { channelCount } from '../ambisonics/channels.js';
import { maxReChannelWeights } from '../ambisonics/maxre.js';
import { checkHrirSet } from './decoder/check-hrir-set.js';
import { designVls } from './decoder/vls.js';
import { designMagLs } from './decoder/magls.js';
import { designMixed } from './decoder/mixed.js';
import { applyDualBandWeights, maxReCrossoverHz } from './decoder/maxre-crossover.js';

/**
 * @typedef {object} DesignOptions
 * @property {import('../acoustics/types.js').AmbiType} type
 * @property {number} order
 * @property {'vls'|'magls'} method
 * @property {boolean} maxRE
 * @property {'amplitude'|'energy'} [maxRENormalization]  default 'amplitude' (a_0 = 1)
 * @property {number} [maxRECrossoverHz]  max-rE only above this (dual band); default
 *   maxReCrossoverHz(order) = max(N c / (2 pi r), 2 kHz); 0 = full band
 * @property {number} [fftSize]         magls only
 * @property {number} [regularization]  magls only
 * @property {number} [cutOnHz]         magls only
 * @property {number} [length]          magls only: output taps
 */

/**
 * @param {import('./types.js').HrirSet} hrirSet
 * @param {DesignOptions} options
 * @returns {import('./types.js').DecoderFilters}  at the set's sample rate
 */
export function designDecoder(hrirSet, options) {
  if (options == null || typeof options !== 'object') throw new TypeError('designDecoder needs an options object {type, order, method, maxRE}');
  const { type, order, method } = options;
  const maxRE = options.maxRE ?? false;
  const channels = channelCount(type, order);
  if (method !== 'vls' && method !== 'magls') {
    throw new RangeError(`decoder method must be 'vls' or 'magls', got ${JSON.stringify(method)}`);
  }
  if (typeof maxRE !== 'boolean') throw new TypeError(`maxRE must be a boolean, got ${JSON.stringify(maxRE)}`);
  const crossover = options.maxRECrossoverHz;
  if (crossover !== undefined && !(typeof crossover === 'number' && crossover >= 0)) {
    throw new RangeError(`maxRECrossoverHz must be a number >= 0 (0: full band), got ${JSON.stringify(crossover)}`);
  }
  checkHrirSet(hrirSet);
  const f = type === 'mixed' ? designMixed(hrirSet, order, method, options)
    : method === 'vls' ? designVls(hrirSet, type, order) : designMagLs(hrirSet, type, order, options);
  // max-rE is the diag{a_N} of paper eq. (2), applied to the channels' filters above the crossover.
  const weighted = maxRE
    ? applyDualBandWeights(f, maxReChannelWeights(type, order, { normalization: options.maxRENormalization ?? 'amplitude' }),
      hrirSet.sampleRate, crossover ?? maxReCrossoverHz(order))
    : f;
  const toFloat32 = (/** @type {Float64Array} */ h) => Float32Array.from(h);
  return {
    type, order, channels,
    sampleRate: hrirSet.sampleRate,
    length: weighted.length,
    left: weighted.left.map(toFloat32),
    right: weighted.right.map(toFloat32),
    method, maxRE,
  };
}
