// Web Worker entry: decoder design (MagLS takes a few hundred ms at order 4) runs here so that
// switching order or HRTF never stalls the page's animation or input. Protocol:
//   in:  {id, set?: HrirSet, setId, options}   (the set is sent once per setId, then reused)
//   out: {id, ok: true, filters: DecoderFilters} (typed arrays transferred) | {id, ok: false, message}
import { designDecoder } from './design.js';

/** @type {Map<number, import('./types.js').HrirSet>} */
const sets = new Map();

self.onmessage = (event) => {
  const { id, set, setId, options } = event.data ?? {};
  try {
    if (set) {
      sets.clear(); // only the current HRTF is worth keeping
      sets.set(setId, set);
    }
    const hrirSet = sets.get(setId);
    if (!hrirSet) throw new Error('the design worker has no HRIR set for this request');
    const filters = designDecoder(hrirSet, options);
    const transfer = [...filters.left, ...filters.right].map((a) => a.buffer);
    self.postMessage({ id, ok: true, filters }, transfer);
  } catch (e) {
    self.postMessage({ id, ok: false, message: e && e.message ? e.message : String(e) });
  }
};
