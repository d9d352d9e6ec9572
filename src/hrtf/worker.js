// Web Worker entry: SOFA parsing runs here so h5wasm (~4 MB) loads only when a user opens a SOFA
// file, and a slow or misbehaving file never freezes the page. Protocol:
//   in:  {id, bytes: ArrayBuffer, name}
//   out: {id, ok: true, set: HrirSet} (typed arrays transferred) | {id, ok: false, message, fatal}

import { HrtfError } from './sofa/HrtfError.js';

self.onmessage = async (event) => {
  const { id, bytes, name } = event.data ?? {};
  try {
    if (!(bytes instanceof ArrayBuffer)) throw new HrtfError('the worker received no file bytes');
    const { readSofa } = await import('./sofa/readSofa.js');
    const set = await readSofa(new Uint8Array(bytes), { name });
    self.postMessage({ id, ok: true, set }, [set.azimuth.buffer, set.elevation.buffer, set.left.buffer, set.right.buffer]);
  } catch (e) {
    const message = e instanceof HrtfError ? e.message : `${name}: unexpected error in the HRTF worker (${e && e.message})`;
    self.postMessage({ id, ok: false, message, fatal: Boolean(e && e.fatal) });
  }
};
