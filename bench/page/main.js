// The benchmark page: bench/run.js drives it through window.bench, one case per call, so each
// render can be timed and probed from the Node side.
import { runOurs } from './oursCase.js';
import { runPanner, holdHrtfDatabase } from './pannerCase.js';
import { runResonance } from './resonanceCase.js';
import { sofaTimes, designTimes, resampleTime } from './setupTimes.js';
import { startupTime } from './startup.js';
import { builtCounts } from './pruning.js';
import { decoderFor } from './decoders.js';
import { encoderCheck } from './encoderCheck.js';
import { runSilence } from './silenceCase.js';

// run.js passes one value: an array is the argument list.
/** @param {(...a:any[]) => Promise<any>} f */
const guarded = (f) => async (arg) => {
  try {
    return { ok: true, value: await f(...(Array.isArray(arg) ? arg : [arg])) };
  } catch (e) {
    return { ok: false, error: e && e.stack ? String(e.stack) : String(e) };
  }
};

/** @type {any} */ (window).bench = {
  ours: guarded((spec) => runOurs(spec)),
  encoderCheck: guarded(encoderCheck),
  silence: guarded(runSilence),
  panner: guarded(runPanner),
  resonance: guarded(runResonance),
  sofa: guarded(sofaTimes),
  design: guarded(designTimes),
  resample: guarded(resampleTime),
  startup: guarded(startupTime),
  counts: guarded(builtCounts),
  prepare: guarded(async (layouts) => {
    holdHrtfDatabase();
    for (const { type, order } of layouts) await decoderFor(type, order);
    return true;
  }),
  heap: guarded(async () => {
    const m = /** @type {any} */ (performance).memory;
    return m ? { used: m.usedJSHeapSize, total: m.totalJSHeapSize, limit: m.jsHeapSizeLimit } : null;
  }),
  userAgent: () => navigator.userAgent,
};
document.getElementById('state').textContent = 'ready';
