// Drives engine.tick() from requestAnimationFrame (display rate, >= 60 Hz on usual screens) while
// the listener moves or a crossfade runs, and stops requesting frames when nothing changes, so an
// idle page costs nothing. Any engine activity (setPose, setPlan, ...) restarts it.

/**
 * @param {import('./engine.js').WalkEngine} engine
 * @param {{requestFrame?: (cb: () => void) => number, cancelFrame?: (id:number) => void}} [hooks]
 *   default requestAnimationFrame / cancelAnimationFrame
 * @returns {{stop: () => void, running: () => boolean}}
 */
export function startAnimationLoop(engine, hooks = {}) {
  const request = hooks.requestFrame ?? ((cb) => globalThis.requestAnimationFrame(cb));
  const cancel = hooks.cancelFrame ?? ((id) => globalThis.cancelAnimationFrame(id));
  /** @type {number|null} */
  let pending = null;
  let stopped = false;
  const frame = () => {
    pending = null;
    if (stopped) return;
    const busy = engine.tick();
    if (busy) pending = request(frame);
  };
  const wake = () => {
    if (!stopped && pending == null) pending = request(frame);
  };
  engine.onActivity = wake;
  wake();
  return {
    stop() {
      stopped = true;
      if (pending != null) cancel(pending);
      pending = null;
      engine.onActivity = () => {};
    },
    running: () => pending != null,
  };
}
