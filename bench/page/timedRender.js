// One measured offline render. The render thread is suspended after its first quantum and before its
// last one; at those two points the Node side reads the audio threads' CPU clocks (window.benchCpu),
// so graph start-up and tear-down fall outside the measured span. In between, the context is
// suspended at every control tick and `tick(t)` schedules the next parameter ramps, as the page's
// animation loop would. Ticks run while rendering is suspended, so their time is measured and taken
// out of the wall time: in a live context they run in parallel on the main thread. A tick may return
// a promise (the worklet encoder's sync: its gains must have arrived before the render goes on);
// the wait is measured apart and also taken out of the wall time.

/**
 * @typedef {object} RenderTiming
 * @property {number} renderedSeconds  audio between the two probes
 * @property {number} wallMs           wall time between the probes, tick handlers excluded
 * @property {number} tickMs           main-thread time spent in tick(t)
 * @property {number} syncMs           time spent waiting for the promises tick(t) returned
 * @property {number} ticks
 * @property {number} quanta           128-frame quanta between the probes
 * @property {boolean} peakOk          output is finite and not silent
 */

/**
 * @param {OfflineAudioContext} ctx  graph built, sources started
 * @param {object} o
 * @param {(t:number) => (void|Promise<void>)} [o.tick]
 * @param {number} [o.tickRate]   Hz, default 50
 * @param {number} o.timeoutMs
 * @param {string} o.label
 * @param {Record<string, number>} [o.marks]  more CPU probes: name -> time in s (inside the render)
 * @param {(b: AudioBuffer) => void} [o.onRendered]  sees the output before it is dropped
 * @returns {Promise<RenderTiming>}
 */
export async function timedRender(ctx, o) {
  const probe = /** @type {any} */ (globalThis).benchCpu ?? (async () => {});
  const q = 128 / ctx.sampleRate;
  const quanta = Math.floor(ctx.length / 128);
  if (quanta < 8) throw new RangeError(`${o.label}: render too short (${quanta} quanta)`);
  const first = 1, last = quanta - 1;
  /** @type {Map<number, Set<string>>} */
  const at = new Map();
  const add = (qi, what) => { if (!at.has(qi)) at.set(qi, new Set()); at.get(qi).add(what); };
  add(first, 'start');
  add(last, 'end');
  for (const [name, t] of Object.entries(o.marks ?? {})) {
    const qi = Math.round(t / q);
    if (!(qi > first && qi < last)) throw new RangeError(`${o.label}: probe "${name}" at ${t} s is outside the measured span`);
    add(qi, `mark:${name}`);
  }
  const tickRate = o.tickRate ?? 50;
  if (o.tick) {
    for (let k = 1; ; k++) {
      const qi = Math.round(k / tickRate / q);
      if (qi >= last) break;
      if (qi > first) add(qi, 'tick');
    }
  }
  let t0 = 0, t1 = 0, tickMs = 0, syncMs = 0, ticks = 0;
  let failure = null;
  for (const [qi, what] of at) {
    ctx.suspend(qi * q).then(async () => {
      try {
        if (what.has('end')) { t1 = performance.now(); await probe('end'); }
        for (const w of what) if (w.startsWith('mark:')) await probe(w.slice(5));
        if (what.has('tick')) {
          const s = performance.now();
          const pending = o.tick(qi * q);
          const m = performance.now();
          tickMs += m - s;
          if (pending) { await pending; syncMs += performance.now() - m; }
          ticks++;
        }
        if (what.has('start')) { await probe('start'); t0 = performance.now(); }
      } catch (e) {
        failure = failure ?? e;
      }
      return ctx.resume();
    });
  }
  let timer;
  const timeout = new Promise((_, reject) => {
    timer = setTimeout(() => reject(new Error(`${o.label}: the offline render did not finish within ${Math.round(o.timeoutMs / 1000)} s (hang)`)), o.timeoutMs);
  });
  let rendered;
  try {
    rendered = await Promise.race([ctx.startRendering(), timeout]);
  } finally {
    clearTimeout(timer);
  }
  if (failure) throw failure;
  if (o.onRendered) o.onRendered(rendered);
  // Ticks between the probes only: the start probe runs after a tick sharing its quantum.
  return {
    renderedSeconds: (last - first) * q,
    wallMs: t1 - t0 - tickMs - syncMs,
    tickMs,
    syncMs,
    ticks,
    quanta: last - first,
    peakOk: outputLooksAlive(rendered),
  };
}

/** @param {AudioBuffer} b */
function outputLooksAlive(b) {
  let peak = 0;
  for (let c = 0; c < b.numberOfChannels; c++) {
    const x = b.getChannelData(c);
    for (let i = 0; i < x.length; i += 7) {
      const v = Math.abs(x[i]);
      if (!Number.isFinite(v)) return false;
      if (v > peak) peak = v;
    }
  }
  return peak > 1e-6;
}
