// The HRIR set and the decoder filters the render cases use, designed once per type and order.
import { unpackHrirSet } from '../../src/hrtf/packed.js';
import { designDecoder } from '../../src/hrtf/design.js';

export const HRIR_URL = '/hrtf/FHK_HRIR_L2354.hrir';

let hrirPromise = null;
/** @type {Map<string, import('../../src/hrtf/types.js').DecoderFilters>} */
const cache = new Map();

/** @returns {Promise<import('../../src/hrtf/types.js').HrirSet>} */
export function benchHrirs() {
  if (!hrirPromise) {
    hrirPromise = fetch(HRIR_URL).then(async (res) => {
      if (!res.ok) throw new Error(`cannot fetch ${HRIR_URL}: HTTP ${res.status}`);
      return unpackHrirSet(new Uint8Array(await res.arrayBuffer()), HRIR_URL);
    });
  }
  return hrirPromise;
}

/**
 * @param {import('../../src/acoustics/types.js').AmbiType} type
 * @param {number} order
 * @param {'vls'|'magls'} [method]  the app's default is magls
 */
export async function decoderFor(type, order, method = 'magls') {
  const key = `${type}/${order}/${method}`;
  if (!cache.has(key)) cache.set(key, designDecoder(await benchHrirs(), { type, order, method, maxRE: false }));
  return cache.get(key);
}
