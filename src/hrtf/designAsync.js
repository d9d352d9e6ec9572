// Designs decoder filters off the main thread in a browser (src/hrtf/designWorker.js), and
// directly where there is no Worker (Node, tests). Requests for the same set reuse the copy the
// worker already holds.

/** @type {Worker|null} */
let worker = null;
let nextId = 1;
/** @type {WeakMap<object, number>} */
const setIds = new WeakMap();
/** @type {Set<number>} sets the current worker has received */
const sent = new Set();
/** @type {Map<number, {resolve: Function, reject: Function}>} */
const pending = new Map();

function getWorker() {
  if (worker) return worker;
  worker = new Worker(new URL('./designWorker.js', import.meta.url), { type: 'module' });
  worker.onmessage = (e) => {
    const { id, ok, filters, message } = e.data;
    const p = pending.get(id);
    if (!p) return;
    pending.delete(id);
    if (ok) p.resolve(filters); else p.reject(new Error(message));
  };
  worker.onerror = (e) => {
    const err = new Error(`the decoder design worker failed: ${e.message || 'could not start it'}`);
    for (const p of pending.values()) p.reject(err);
    pending.clear();
    worker = null;
    sent.clear();
  };
  return worker;
}

/**
 * @param {import('./types.js').HrirSet} hrirSet
 * @param {Parameters<typeof import('./design.js').designDecoder>[1]} options
 * @returns {Promise<import('./types.js').DecoderFilters>}
 */
export function designDecoderAsync(hrirSet, options) {
  if (typeof Worker === 'undefined' || typeof window === 'undefined') {
    // Hidden from Vite: the page's bundle leaves the design code (and its t-designs) to the worker.
    const designPath = './design.js';
    return import(/* @vite-ignore */ designPath).then((m) => m.designDecoder(hrirSet, options));
  }
  let setId = setIds.get(hrirSet);
  if (!setId) { setId = nextId++; setIds.set(hrirSet, setId); }
  const w = getWorker();
  const id = nextId++;
  const first = !sent.has(setId);
  if (first) { sent.clear(); sent.add(setId); }
  return new Promise((resolve, reject) => {
    pending.set(id, { resolve, reject });
    // Structured clone copies the set; the page keeps its own for rendering and display.
    w.postMessage({ id, setId, set: first ? hrirSet : undefined, options });
  });
}
