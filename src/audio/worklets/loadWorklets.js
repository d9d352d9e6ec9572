/// <reference types="vite/client" />
// Registers the project's AudioWorklet processors ('walkthrough-nfc', 'walkthrough-encoder') on a
// context, once per context.
//
// Where the modules come from depends on the runtime:
// - browser (Vite dev, Vite build, Vitest browser mode): `?worker&url` makes Vite bundle each
//   processor with its imports into one file and give its URL (in dev, a module URL whose imports
//   the worklet resolves itself); the import strings must stay literal for Vite to see them;
// - Node (node-web-audio-api): addModule() takes a file path and import()s it, so the processor's
//   relative imports resolve from disk.

const FILES = ['./nfc-processor.js', './encoder-processor.js'];

/** @type {WeakMap<object, Promise<void>>} */
const loaded = new WeakMap();
/** @type {WeakSet<object>} contexts whose load has finished */
const ready = new WeakSet();

function isNode() {
  return typeof process !== 'undefined' && !!(process.versions && process.versions.node) && typeof window === 'undefined';
}

/** @returns {Promise<string[]>} */
async function moduleUrls() {
  if (isNode()) {
    // The base is held in a variable so that Vite does not treat this as an asset reference.
    const base = import.meta.url;
    return FILES.map((f) => decodeURIComponent(new URL(f, base).pathname));
  }
  const mods = await Promise.all([
    import('./nfc-processor.js?worker&url'),
    import('./encoder-processor.js?worker&url'),
  ]);
  return mods.map((m) => m.default);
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
    p = moduleUrls().then(async (urls) => {
      // One after the other: node-web-audio-api starts its worklet thread on the first addModule.
      for (const url of urls) await ctx.audioWorklet.addModule(url);
      ready.add(ctx);
    });
    loaded.set(ctx, p);
    p.catch(() => loaded.delete(ctx));
  }
  return p;
}

/**
 * Whether loadWorklets(ctx) has finished: the engine checks it before it builds worklet nodes, so
 * a missing load is reported as such rather than as the browser's "node name is not defined".
 * @param {BaseAudioContext} ctx
 * @returns {boolean}
 */
export function workletsLoaded(ctx) {
  return !!ctx && ready.has(ctx);
}
