// App-side entry for HRTFs. Results are values, never exceptions: {ok:true, hrirSet} or
// {ok:false, error}, so a failed load cannot take down the current one (see createHrtfHolder).
// Packed .hrir files are decoded right here (no HDF5 needed); SOFA files go to a Web Worker in
// the browser, or to the reader directly in Node (scripts, tests).

import { HrtfError } from './sofa/HrtfError.js';
import { isPackedHrir, unpackHrirSet } from './packed.js';

/** @typedef {import('./types.js').HrirSet} HrirSet */
/** @typedef {{ok:true, hrirSet:HrirSet} | {ok:false, error:HrtfError}} HrtfResult */

/** A corrupt file could in principle make HDF5 loop; past this the worker is killed and replaced. */
export const WORKER_TIMEOUT_MS = 30000;

let worker = null;
let nextId = 1;
const pending = new Map();

function inBrowser() {
  return typeof window !== 'undefined' && typeof Worker !== 'undefined';
}

function dropWorker(reason) {
  if (worker) worker.terminate();
  worker = null;
  for (const { resolve, timer } of pending.values()) {
    clearTimeout(timer);
    resolve({ ok: false, error: new HrtfError(reason) });
  }
  pending.clear();
}

function getWorker() {
  if (!worker) {
    worker = new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
    worker.onmessage = (event) => {
      const { id, ok, set, message, fatal } = event.data ?? {};
      const job = pending.get(id);
      if (!job) return;
      pending.delete(id);
      clearTimeout(job.timer);
      if (ok) {
        job.resolve({ ok: true, hrirSet: set });
      } else {
        job.resolve({ ok: false, error: new HrtfError(message, { fatal }) });
        // After a WASM abort the worker's HDF5 instance is unusable: start a fresh one next time.
        if (fatal) dropWorker('The HRTF worker was restarted');
      }
    };
    worker.onerror = (event) => {
      event.preventDefault?.();
      dropWorker(`The HRTF worker failed: ${event.message || 'could not start it'}`);
    };
  }
  return worker;
}

/**
 * @param {Uint8Array} bytes
 * @param {string} name
 * @returns {Promise<HrtfResult>}
 */
function parseSofaInWorker(bytes, name) {
  return new Promise((resolve) => {
    let w;
    try {
      w = getWorker();
    } catch (e) {
      resolve({ ok: false, error: new HrtfError(`Cannot start the HRTF worker: ${e && e.message}`) });
      return;
    }
    const id = nextId++;
    const timer = setTimeout(() => {
      pending.delete(id);
      resolve({ ok: false, error: new HrtfError(`${name}: reading took longer than ${WORKER_TIMEOUT_MS / 1000} s; the file is probably corrupt`) });
      dropWorker('The HRTF worker was restarted after a timeout');
    }, WORKER_TIMEOUT_MS);
    pending.set(id, { resolve, timer });
    // A copy is transferred so the caller's array stays usable.
    const copy = bytes.slice().buffer;
    w.postMessage({ id, bytes: copy, name }, [copy]);
  });
}

/**
 * Decodes a packed .hrir or a SOFA file.
 * @param {Uint8Array|ArrayBuffer} bytes
 * @param {string} [name]
 * @returns {Promise<HrtfResult>}
 */
export async function loadHrtfFromBytes(bytes, name = 'HRTF file') {
  try {
    const data = bytes instanceof ArrayBuffer ? new Uint8Array(bytes) : bytes;
    if (!(data instanceof Uint8Array)) throw new HrtfError(`${name}: expected file bytes (Uint8Array or ArrayBuffer)`);
    if (data.length === 0) throw new HrtfError(`${name} is empty`);
    if (isPackedHrir(data)) return { ok: true, hrirSet: unpackHrirSet(data, name) };
    if (inBrowser()) return await parseSofaInWorker(data, name);
    // Outside a browser only: the path is hidden from Vite so the page's bundle does not carry a
    // second copy of h5wasm next to the worker's.
    const readerPath = './sofa/readSofa.js';
    const { readSofa } = await import(/* @vite-ignore */ readerPath);
    return { ok: true, hrirSet: await readSofa(data, { name }) };
  } catch (e) {
    return { ok: false, error: e instanceof HrtfError ? e : new HrtfError(`${name}: ${e && e.message}`) };
  }
}

/**
 * @param {string|URL} url
 * @returns {Promise<HrtfResult>}
 */
export async function loadHrtfFromUrl(url) {
  const href = String(url);
  const name = decodeURIComponent(href.split(/[?#]/)[0].split('/').pop() || href);
  let response;
  try {
    response = await fetch(href);
  } catch (e) {
    return { ok: false, error: new HrtfError(`Cannot fetch ${href}: ${e && e.message}`) };
  }
  if (!response.ok) return { ok: false, error: new HrtfError(`Cannot fetch ${href}: HTTP ${response.status} ${response.statusText}`.trim()) };
  let buffer;
  try {
    buffer = await response.arrayBuffer();
  } catch (e) {
    return { ok: false, error: new HrtfError(`Download of ${href} failed: ${e && e.message}`) };
  }
  return loadHrtfFromBytes(new Uint8Array(buffer), name);
}

/**
 * Holds the HRTF in use; a failed load reports its error and leaves the current set in place.
 * @param {HrirSet|null} [initial]
 */
export function createHrtfHolder(initial = null) {
  let current = initial;
  /** @param {HrtfResult} result */
  const adopt = (result) => {
    if (result.ok) current = result.hrirSet;
    return result;
  };
  return {
    /** @returns {HrirSet|null} */
    get current() { return current; },
    /** @param {Uint8Array|ArrayBuffer} bytes @param {string} [name] */
    loadBytes: async (bytes, name) => adopt(await loadHrtfFromBytes(bytes, name)),
    /** @param {string|URL} url */
    loadUrl: async (url) => adopt(await loadHrtfFromUrl(url)),
  };
}
