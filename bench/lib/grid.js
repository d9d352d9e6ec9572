// Which cases run, how long each render is, and which are skipped (and why). The grid is pruned by
// predicted cost, not by hand: a sweep over K stops where one run would take more render-thread
// CPU than the mode allows, and the report names every case it left out.

export const K_FULL = [1, 4, 16, 64, 256];
export const K_QUICK = [1, 4, 16, 64];

/** @typedef {{type:'3D'|'2D'|'mixed', order:number}} Layout */

/** @type {Layout[]} */
export const LAYOUTS_FULL = [
  { type: '3D', order: 1 }, { type: '3D', order: 2 }, { type: '3D', order: 3 }, { type: '3D', order: 4 },
  { type: '2D', order: 1 }, { type: '2D', order: 4 }, { type: '2D', order: 8 }, { type: '2D', order: 15 },
  { type: 'mixed', order: 4 }, { type: 'mixed', order: 10 },
];
/** @type {Layout[]} */
export const LAYOUTS_QUICK = [{ type: '3D', order: 1 }, { type: '3D', order: 4 }, { type: '2D', order: 15 }, { type: 'mixed', order: 10 }];

/** Direct sound plus shoebox image sources: 6 first-order, 18 more at second order. */
export const pathsPerObject = (imageOrder) => [1, 7, 25][imageOrder];

/** @param {Layout} l */
export const channelsOf = (l) => (l.type === '3D' ? (l.order + 1) ** 2 : l.type === '2D' ? 2 * l.order + 1 : 2 * l.order + 2);

/**
 * @param {boolean} quick
 */
export function modeLimits(quick) {
  return quick
    ? { runs: 3, targetCpuMs: 80, maxRunCpuMs: 300, minQuanta: 40, maxSeconds: 1, maxNodes: 20000, budgetMs: 42_000 }
    : { runs: 3, targetCpuMs: 120, maxRunCpuMs: 800, minQuanta: 60, maxSeconds: 3, maxNodes: 60000, budgetMs: 245_000 };
}

/**
 * First guess of render-thread µs per quantum before anything is measured: ~1.5 µs per node whose
 * parameters ramp (a walking listener keeps every path gain ramping), plus the decoder's convolvers.
 * The worklet encoder replaces a path's (N+1)² ramping gains by one multiply-add loop per channel,
 * guessed at a third of a ramping GainNode per channel.
 * @param {'ours'|'panner'|'resonance'} engine
 * @param {number} paths
 * @param {number} channels
 * @param {'worklet'|'nodes'|null} [encoder]
 */
export function guessUsPerQuantum(engine, paths, channels, encoder = 'nodes') {
  if (engine === 'panner') return 10 + 10 * paths;
  const perChannel = encoder === 'worklet' ? 0.5 : 1.5;
  return 20 + 10 * channels + paths * (4.5 + perChannel * channels);
}

/**
 * Nodes one path adds (for the node cap): delay, gain, low-pass on reflections, and one gain per
 * channel with the GainNode encoder or a share of a 32-lane merger with the worklet.
 * @param {number} channels
 * @param {'worklet'|'nodes'|null} [encoder]
 */
export const nodesPerPath = (channels, encoder = 'nodes') => (encoder === 'worklet' ? 4 : channels + 3);

/**
 * Audio length for a case whose cost per quantum is predicted, or a reason to skip it.
 * @param {number} predictedUs
 * @param {number} sampleRate
 * @param {ReturnType<typeof modeLimits>} lim
 * @returns {{duration:number} | {skip:string}}
 */
export function planDuration(predictedUs, sampleRate, lim) {
  const quantumS = 128 / sampleRate;
  const minCpuMs = (lim.minQuanta * predictedUs) / 1000;
  if (minCpuMs > lim.maxRunCpuMs) {
    return { skip: `predicted ${Math.round(predictedUs / 1000)} ms CPU per quantum: even ${lim.minQuanta} quanta exceed the ${lim.maxRunCpuMs} ms per run this mode allows` };
  }
  const quanta = Math.min(Math.round(lim.maxSeconds / quantumS), Math.max(lim.minQuanta, Math.ceil((lim.targetCpuMs * 1000) / predictedUs)));
  // +3 quanta: the probes sit one quantum in from each end.
  return { duration: (quanta + 3) * quantumS };
}
