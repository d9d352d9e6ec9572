// Entry point of the binaural decoder design: SH-domain filters for one Ambisonics type and order
// from an HRIR set, both ears designed independently (measured heads are not symmetric, so nothing
// is mirrored). Methods and equations: docs/decoders.md.

import { channelCount } from '../ambisonics/channels.js';
import { maxReChannelWeights } from '../ambisonics/maxre.js';
import { checkHrirSet } from './decoder/check-hrir-set.js';
import { designVls } from './decoder/vls.js';
import { designMagLs } from './decoder/magls.js';

/**
 * @typedef {object} DesignOptions
 * @property {import('../acoustics/types.js').AmbiType} type
 * @property {number} order
 * @property {'vls'|'magls'} method
 * @property {boolean} maxRE
 * @property {'amplitude'|'energy'} [maxRENormalization]  default 'amplitude' (a_0 = 1)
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
  checkHrirSet(hrirSet);
  const f = method === 'vls' ? designVls(hrirSet, type, order) : designMagLs(hrirSet, type, order, options);
  // max-rE is the diag{a_N} of paper eq. (2), applied to the channels before the filters.
  const a = maxRE ? maxReChannelWeights(type, order, { normalization: options.maxRENormalization ?? 'amplitude' }) : null;
  const scale = (/** @type {Float64Array} */ h, /** @type {number} */ i) => {
    const out = new Float32Array(h.length);
    const g = a ? a[i] : 1;
    for (let t = 0; t < h.length; t++) out[t] = g * h[t];
    return out;
  };
  return {
    type, order, channels,
    sampleRate: hrirSet.sampleRate,
    length: f.length,
    left: f.left.map(scale),
    right: f.right.map(scale),
    method, maxRE,
  };
}
