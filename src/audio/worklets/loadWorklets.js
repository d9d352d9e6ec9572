/// <reference types="vite/client" />
// Registers the project's AudioWorklet processors on a context, once per context.
//
// Where the module comes from depends on the runtime:
// - browser (Vite dev, Vite build, Vitest browser mode): `?worker&url` makes Vite bundle the
//   processor with its imports into one file and give its URL (in dev, a module URL whose imports
//   the worklet resolves itself);
// - Node (node-web-audio-api): addModule() takes a file path and import()s it, so the processor's
//   relative imports resolve from disk.

const NFC_FILE = './nfc-processor.js';

/** @type {WeakMap<object, Promise<void>>} */
const loaded = new WeakMap();

function isNode() {
  return typeof process !== 'undefined' && !!(process.versions && process.versions.node) && typeof window === 'undefined';
}

/** @returns {Promise<string>} */
async function nfcModuleUrl() {
  if (isNode()) {
    // The base is held in a variable so that Vite does not treat this as an asset reference.
    const base = import.meta.url;
    return decodeURIComponent(new URL(NFC_FILE, base).pathname);
  }
  const mod = await import('./nfc-processor.js?worker&url');
  return mod.default;
}

/**
 * Add every Walkthrough worklet processor to `ctx` (idempotent: later calls return the first
 * call's promise; a failed load may be retried).
 * @param {BaseAudioContext} ctx
 * @returns {Promise<void>}
 */
export function loadWorklets(ctx) {
  if (!ctx || !ctx.audioWorklet || typeof ctx.audioWorklet.addModule !== 'function') {
    return Promise.reject(new TypeError('loadWorklets: the context has no audioWorklet (needs a secure context and a Web Audio implementation with AudioWorklet)'));
  }
  let p = loaded.get(ctx);
  if (!p) {
    p = nfcModuleUrl().then((url) => ctx.audioWorklet.addModule(url));
    loaded.set(ctx, p);
    p.catch(() => loaded.delete(ctx));
  }
  return p;
}
