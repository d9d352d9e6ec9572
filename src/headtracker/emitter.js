// The small event API every head-tracking source shares: on(type, fn) returns its own "off".

/**
 * @template {Record<string, any>} Events
 * @returns {{on<K extends keyof Events & string>(type: K, fn: (e: Events[K]) => void): () => void,
 *   emit<K extends keyof Events & string>(type: K, payload: Events[K]): void, clear(): void}}
 */
export function createEmitter() {
  /** @type {Map<string, Set<Function>>} */
  const listeners = new Map();
  return {
    on(type, fn) {
      if (typeof fn !== 'function') throw new TypeError(`listener for "${type}" must be a function`);
      if (!listeners.has(type)) listeners.set(type, new Set());
      listeners.get(type).add(fn);
      return () => { listeners.get(type)?.delete(fn); };
    },
    emit(type, payload) {
      for (const fn of [...(listeners.get(type) ?? [])]) {
        try {
          fn(payload);
        } catch (err) {
          // One broken listener (say, the UI) must not stop the audio engine hearing the head;
          // rethrown later so it still reaches the console.
          queueMicrotask(() => { throw err; });
        }
      }
    },
    clear() { listeners.clear(); },
  };
}
