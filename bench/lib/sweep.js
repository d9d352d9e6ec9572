// Runs one engine/setting over K: predicts each render's cost from the previous K (cost scales with
// the number of paths), sizes the render to that, repeats it, and stops the sweep once a case would
// cost more than the mode allows.
import { planDuration, guessUsPerQuantum, nodesPerPath, channelsOf, pathsPerObject } from './grid.js';
import { median, relativeSpread } from './stats.js';

export const RATE = 48000;

/**
 * @typedef {object} SweepSetting
 * @property {'ours'|'panner'|'resonance'} engine
 * @property {'3D'|'2D'|'mixed'} type   for panner: unused; for resonance: its order is `order`
 * @property {number} order
 * @property {0|1|2} imageOrder          resonance: 0 (its room is its own)
 * @property {boolean} [nfc]
 * @property {boolean} [still]           listener standing still (no parameter ramps)
 * @property {'worklet'|'nodes'} [encoder] ours: eq. (1) in one AudioWorklet or a GainNode per path
 *                                         and channel (docs/engine.md); absent = the plan's default
 */

/** @param {SweepSetting} s */
export const encoderOf = (s) => (s.engine === 'ours' ? s.encoder ?? 'worklet' : null);

/**
 * @param {SweepSetting} s
 */
export function settingLabel(s) {
  if (s.engine === 'panner') return `PannerNode HRTF, image order ${s.imageOrder}`;
  if (s.engine === 'resonance') return `Resonance Audio order ${s.order} (room on)`;
  const enc = encoderOf(s) === 'nodes' ? 'GainNode encoder' : 'worklet';
  return `ours ${s.type} N=${s.order}, image order ${s.imageOrder}, ${enc}${s.nfc ? ', NFC on all' : ''}${s.still ? ', standing still' : ''}`;
}

/**
 * @param {import('./session.js').BenchSession} session
 * @param {SweepSetting} s
 * @param {number[]} ks
 * @param {ReturnType<import('./grid.js').modeLimits>} lim
 * @param {{deadline:number, errors:string[], log:(m:string) => void}} ctx
 */
export async function runSweep(session, s, ks, lim, ctx) {
  const channels = s.engine === 'resonance' ? (s.order + 1) ** 2 : s.engine === 'panner' ? 0 : channelsOf(s);
  const per = s.engine === 'resonance' ? 1 : pathsPerObject(s.imageOrder);
  const points = [];
  /** @type {{paths:number, us:number}|null} */
  let last = null;
  let stopped = '';
  for (const K of ks) {
    const paths = K * per;
    const encoder = encoderOf(s);
    const base = { engine: s.engine, encoder, type: s.type, order: s.order, imageOrder: s.imageOrder, nfc: !!s.nfc, still: !!s.still, K, paths };
    if (stopped) { points.push({ ...base, skipped: stopped }); continue; }
    const nodes = paths * nodesPerPath(channels, encoder);
    if (s.engine === 'ours' && nodes > lim.maxNodes) {
      stopped = `graph of ~${nodes} nodes exceeds this mode's ${lim.maxNodes}-node cap`;
      points.push({ ...base, skipped: stopped });
      continue;
    }
    if (Date.now() > ctx.deadline) {
      stopped = 'time budget of the run used up';
      points.push({ ...base, skipped: stopped });
      continue;
    }
    const predicted = last ? (last.us * paths) / last.paths : guessUsPerQuantum(s.engine, paths, channels, encoder);
    const d = planDuration(predicted, RATE, lim);
    if ('skip' in d) { stopped = d.skip; points.push({ ...base, skipped: stopped }); continue; }
    const runs = [];
    for (let r = 0; r < lim.runs; r++) {
      const spec = { type: s.type, order: s.order, imageOrder: s.imageOrder, nfc: !!s.nfc, still: !!s.still, encoder: encoder ?? undefined, K, duration: d.duration, resonanceOrder: s.order, timeoutMs: 60_000 };
      const res = await session.call(s.engine, spec, 90_000);
      if (!res.ok) {
        ctx.errors.push(`${settingLabel(s)}, K=${K}: ${res.error}`);
        break;
      }
      const v = res.value;
      if (!v.peakOk) ctx.errors.push(`${settingLabel(s)}, K=${K}: the output is silent or not finite`);
      if (v.countsMatch === false) ctx.errors.push(`${settingLabel(s)}, K=${K}: NODE COUNT MISMATCH between plan.counts and the built graph`);
      if (encoder && v.encoder !== encoder) ctx.errors.push(`${settingLabel(s)}, K=${K}: asked for the ${encoder} encoder, the plan built ${v.encoder}`);
      const cpuMs = res.cpuMs;
      runs.push({
        cpuMs, wallMs: v.wallMs, tickMs: v.tickMs, syncMs: v.syncMs ?? 0, ticks: v.ticks, buildMs: v.buildMs, quanta: v.quanta, renderedSeconds: v.renderedSeconds,
        usPerQuantum: ((cpuMs ?? v.wallMs) * 1000) / v.quanta,
        wallUsPerQuantum: (v.wallMs * 1000) / v.quanta,
      });
      base.nodes = v.nodes;
      base.countsMatch = v.countsMatch;
    }
    if (runs.length < lim.runs) { points.push({ ...base, skipped: 'failed (see errors)' }); stopped = 'an earlier K failed'; continue; }
    const us = runs.map((r) => r.usPerQuantum);
    const wall = runs.map((r) => r.wallUsPerQuantum);
    const budget = (128 / RATE) * 1e6;
    const point = {
      ...base,
      runs,
      cpuMeasured: runs.every((r) => r.cpuMs !== null),
      usPerQuantum: median(us),
      // The least disturbed run: on a shared machine other load only ever adds time.
      minUsPerQuantum: Math.min(...us),
      spread: relativeSpread(us),
      wallUsPerQuantum: median(wall),
      wallSpread: relativeSpread(wall),
      rtfCpu: budget / median(us),
      rtfWall: budget / median(wall),
      buildMs: median(runs.map((r) => r.buildMs)),
      tickUsPerTick: median(runs.map((r) => (r.ticks ? (r.tickMs * 1000) / r.ticks : 0))),
    };
    points.push(point);
    last = { paths, us: point.usPerQuantum };
    ctx.log(`  K=${String(K).padStart(3)} paths=${String(paths).padStart(5)}  ${point.usPerQuantum.toFixed(0).padStart(7)} µs/quantum (±${(100 * point.spread).toFixed(0)}%)  RTF cpu ${point.rtfCpu.toFixed(2)} wall ${point.rtfWall.toFixed(2)}`);
  }
  return { setting: s, label: settingLabel(s), points };
}
